// Shrink sets for pillowing given as regions of space: the hexes whose centroid (the average of
// their 8 corners) lies in an axis-aligned box or a ball. Boundary cases count as inside.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// box = {x0, y0, z0, x1, y1, z1}; throws UsageError when x0 > x1 (or y, z).
std::vector<std::uint8_t> hexes_in_box(const HexMesh& mesh, const std::array<double, 6>& box);
// Throws UsageError when the radius is negative or not finite.
std::vector<std::uint8_t> hexes_in_sphere(const HexMesh& mesh, const std::array<double, 3>& centre, double radius);

// The centroid of hex h.
Point3 hex_centroid(const HexMesh& mesh, HexId h);

}  // namespace hexproof::generators
