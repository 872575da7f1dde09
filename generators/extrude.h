// Extruding a planar quad mesh along +z into layers of hexes (the simplest sweep), and the
// k-gon "fan" quad mesh whose centre vertex has valence k: extruded, it gives an interior
// singular edge column of valence k.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

struct QuadMesh2 {
  std::vector<double> xy;                           // 2 per point
  std::vector<std::array<std::uint32_t, 4>> quads;  // counter-clockwise seen from +z
};

// `layers` >= 1 layers of height `height` each. Vertex (p, l) gets id l * points + p; hex
// (q, l) gets id l * quads + q.
HexMesh extrude(const QuadMesh2& base, std::uint32_t layers, double height = 1.0);

// A regular k-gon (k >= 3) split into k quads around its centre: corners, side midpoints and
// the centre (valence k).
QuadMesh2 polygon_fan(std::uint32_t k);

}  // namespace hexproof::generators
