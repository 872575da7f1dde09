// The body every libFuzzer harness shares: read the input, accept only ParseError as a way to
// fail, and check that whatever was accepted survives a write/read round trip through every
// writable format unchanged. Anything else (another exception, a crash, a sanitizer report, a
// changed mesh) is a finding.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"

namespace hexproof::fuzz {

// Small enough that a gzip bomb inside a -max_len input cannot reach the RSS limit.
inline constexpr std::uint64_t kMaxDecompressedBytes = 16 << 20;

inline int read_and_round_trip(std::string_view bytes, const char* name, MeshFormat format) {
  ReadOptions options;
  options.max_decompressed_bytes = kMaxDecompressedBytes;
  ReadResult r;
  try {
    r = read_mesh_bytes(bytes, name, format, options);
  } catch (const ParseError&) {
    return 0;
  }
  for (MeshFormat out : {MeshFormat::kMedit, MeshFormat::kVtkLegacy, MeshFormat::kVtu}) {
    const std::string written = write_mesh_bytes(r.mesh, out, false);
    const ReadResult back = read_mesh_bytes(written, "round-trip", out, options);
    if (!(back.mesh == r.mesh)) {
      std::fprintf(stderr, "round trip through %s changed the mesh\n", format_name(out));
      std::abort();
    }
  }
  return 0;
}

}  // namespace hexproof::fuzz
