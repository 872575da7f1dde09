// Unions of unit cubes (voxels), each subdivided n x n x n: the meshes polycube methods make,
// before any padding layer.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

using Voxel = std::array<std::int32_t, 3>;

// Hexes are ordered voxel by voxel (in the given order), then k, j, i inside a voxel; vertices
// by their lattice position (z, then y, then x). Duplicate voxels are rejected with
// UsageError; voxels need not be connected.
HexMesh make_polycube(const std::vector<Voxel>& voxels, std::uint32_t subdivisions);

// A random face-connected set of up to `count` voxels grown from (0,0,0): each step adds an
// empty face neighbour of a random voxel of the set. A voxel is skipped when it would make two
// voxels (or two empty cells) meet only along an edge or at a corner, since the polycube's
// boundary would then not be a manifold surface; growth that closes a loop gives tunnels
// (genus) and cavities are possible. Stops early, with fewer voxels, when no neighbour can be
// added after many tries. Voxels that would make a "saddle" corner (four voxels winding around a
// lattice point, where two parallel boundary quads face opposite ways) are skipped too: no
// padding layer of straight-edged hexes is untangled there, and `--pad` must stay valid. Same
// seed, same voxels in the same order.
std::vector<Voxel> random_voxels(std::uint32_t count, std::uint64_t seed);

}  // namespace hexproof::generators
