// Structured box grids: the simplest valid hex meshes, used by tests and benchmarks.
#pragma once

#include <cstdint>

#include "reference/mesh/hex_mesh.h"

namespace hexproof {

// An nx x ny x nz grid of unit cubes filling [0,nx] x [0,ny] x [0,nz]. Vertex (i,j,k) has id
// i + (nx+1)*(j + (ny+1)*k); hex (i,j,k) has id i + nx*(j + ny*k). All hexes positively
// oriented. Throws std::invalid_argument when a size is 0 or the mesh would exceed the id limits.
HexMesh make_grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz);

}  // namespace hexproof
