// Revolving a square cross-section around the z axis, optionally turning it by quarter turns
// over the loop. With one quarter turn the sheets of the two cross-section directions become
// one self-intersecting sheet; with two, each of them becomes a Moebius band (non-orientable).
#pragma once

#include <cstdint>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// An m x m grid cross-section on [r0, r0 + 1] x [-0.5, 0.5] in the (r, z) plane, swept through
// `steps` >= 3 steps around the z axis while turning by `quarter_turns` * 90 degrees about its
// centre; the last layer is glued to the first with the matching rotation of grid points.
// Local hex axes: x radial, y around the loop, z vertical (positively oriented).
HexMesh revolve_square(std::uint32_t m, std::uint32_t steps, std::uint32_t quarter_turns, double r0 = 2.0);

}  // namespace hexproof::generators
