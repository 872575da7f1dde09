// libFuzzer harness for the vtu reader (see fuzz_reader.h).
#include "fuzz/fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexproof::fuzz::read_and_round_trip({reinterpret_cast<const char*>(data), size}, "fuzz.vtu",
                                             hexproof::MeshFormat::kVtu);
}
