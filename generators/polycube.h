// Unions of unit cubes (voxels), each subdivided n x n x n: the meshes polycube methods make,
// before any padding layer.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof {

using Voxel = std::array<std::int32_t, 3>;

// Hexes are ordered voxel by voxel (in the given order), then k, j, i inside a voxel; vertices
// by their lattice position (z, then y, then x). Duplicate voxels are rejected with
// std::invalid_argument; voxels need not be connected.
HexMesh make_polycube(const std::vector<Voxel>& voxels, std::uint32_t subdivisions);

}  // namespace hexproof
