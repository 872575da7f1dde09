// The centre of a hex (mean of its 8 corners) appended as 3 floats: where the explorer draws a
// hex's dot, a chord's polyline passes and a feature vertex's hexes are marked.
// Internal (hexproof::detail): a helper of the explorer export, not part of the library API.
#pragma once

#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::detail {

inline void append_hex_centre(std::vector<float>& out, const HexMesh& mesh, HexId h) {
  double s[3] = {0, 0, 0};
  for (std::uint32_t v : mesh.hex(h)) {
    const Point3 p = mesh.point(VertexId(v));
    s[0] += p.x, s[1] += p.y, s[2] += p.z;
  }
  out.insert(out.end(), {static_cast<float>(s[0] / 8), static_cast<float>(s[1] / 8), static_cast<float>(s[2] / 8)});
}

}  // namespace hexproof::detail
