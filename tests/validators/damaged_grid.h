// A RapidCheck generator of small defective meshes for the validator properties: a grid with
// some hexes removed and some vertices replaced by others, which pinches, glues and folds it
// (non-manifold edges and faces, hexes with repeated vertices).
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "generators/grid.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::testing {

// Call inside a property. Without `repeats`, hexes left with a repeated vertex are dropped.
inline HexMesh damaged_grid(bool repeats) {
  using u32 = std::uint32_t;
  const auto nx = *rc::gen::inRange<u32>(1, 4), ny = *rc::gen::inRange<u32>(1, 4), nz = *rc::gen::inRange<u32>(1, 3);
  HexMesh m = generators::make_grid(nx, ny, nz);
  const auto removed = *rc::gen::container<std::vector<u32>>(rc::gen::inRange<u32>(0, nx * ny * nz));
  const auto nv = static_cast<u32>(m.vertex_count());
  const auto merges = *rc::gen::container<std::vector<std::pair<u32, u32>>>(
      rc::gen::pair(rc::gen::inRange<u32>(0, nv), rc::gen::inRange<u32>(0, nv)));
  std::vector<u32> kept;
  for (u32 h = 0; h < m.hex_count(); ++h) {
    if (std::find(removed.begin(), removed.end(), h) != removed.end()) continue;
    std::array<u32, 8> hv{};
    std::copy_n(m.hex(HexId(h)).begin(), 8, hv.begin());
    for (const auto& [from, to] : merges) std::replace(hv.begin(), hv.end(), from, to);
    std::array<u32, 8> sorted = hv;
    std::sort(sorted.begin(), sorted.end());
    if (!repeats && std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
    kept.insert(kept.end(), hv.begin(), hv.end());
  }
  m.hex_vertices = kept;
  return m;
}

}  // namespace hexproof::testing
