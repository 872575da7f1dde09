// libFuzzer harness for gzip input: the first byte picks the format inside (0 Medit, 1 legacy
// VTK, 2 VTU, 3 OVM), the rest is the file, normally gzip data (see fuzz_reader.h).
#include "fuzz/fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static constexpr hexproof::MeshFormat kFormats[] = {hexproof::MeshFormat::kMedit, hexproof::MeshFormat::kVtkLegacy,
                                                      hexproof::MeshFormat::kVtu, hexproof::MeshFormat::kOvm};
  static constexpr const char* kNames[] = {"fuzz.mesh.gz", "fuzz.vtk.gz", "fuzz.vtu.gz", "fuzz.ovm.gz"};
  const int pick = data[0] % 4;
  return hexproof::fuzz::read_and_round_trip({reinterpret_cast<const char*>(data) + 1, size - 1}, kNames[pick],
                                             kFormats[pick]);
}
