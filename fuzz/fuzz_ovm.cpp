// libFuzzer harness for the ovm reader (see fuzz_reader.h).
#include "fuzz/fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexproof::fuzz::read_and_round_trip({reinterpret_cast<const char*>(data), size}, "fuzz.ovm",
                                             hexproof::MeshFormat::kOvm);
}
