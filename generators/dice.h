// Dicing ([SJ08] §3.2.1.2): splitting sheets into k parallel copies. Every hex that a
// diced sheet crosses is cut into k layers across that sheet; a hex crossed by diced sheets
// along several axes is cut along each. New points lie on the edges, faces and interiors of
// the old hexes (linear, bilinear, trilinear), so the result conforms and keeps the geometry.
// Dicing every sheet k times multiplies the hex count by k^3. The old vertices keep their ids
// and coordinates; the new points are appended after them.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// `diced` flags the fine dual sheets (FineDual numbering) to split; empty means all sheets.
// Throws UsageError when k is 0 or the flags have the wrong size, InputError when the mesh is
// not manifold, and std::length_error when the result would exceed the id limits.
HexMesh dice(const HexMesh& mesh, std::uint32_t k, const std::vector<std::uint8_t>& diced = {});

// The sheet (FineDual numbering) that contains the mesh edge a-b, for `dice --edge A,B`.
// Throws UsageError when a-b is not an edge of the mesh.
std::uint32_t sheet_of_edge(const HexMesh& mesh, std::uint32_t a, std::uint32_t b);

}  // namespace hexproof::generators
