// Structured box grids: the simplest valid hex meshes, used by tests and benchmarks.
#pragma once

#include <cstdint>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// An nx x ny x nz grid of unit cubes filling [0,nx] x [0,ny] x [0,nz]. Vertex (i,j,k) has id
// i + (nx+1)*(j + (ny+1)*k); hex (i,j,k) has id i + nx*(j + ny*k). All hexes positively
// oriented. Throws UsageError when a size is 0 or the mesh would exceed the id limits.
HexMesh make_grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz);

enum class GridWarp { kNone, kAffine, kSmooth };

// Moves the grid's points without tangling it: kAffine applies a fixed shear and stretch
// (determinant 1.2 > 0); kSmooth adds a sine displacement of at most 0.15 cell along each axis,
// varying along the two others, whose Jacobian stays positive (|d/dx| <= 0.15 * 2 pi / 8 < 1).
HexMesh warp_grid(HexMesh grid, GridWarp warp);

}  // namespace hexproof::generators
