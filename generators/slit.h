// A grid with an unstitched seam: a zero-width slit whose mouth was left glued, the defect some
// published meshes carry (see reference/mesh/seams.h). The tests of seams and --unglue use it.
#pragma once

#include <cstdint>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// make_grid(nx, ny, nz) cut along the plane x = `at` over 0 <= y <= `depth`, every z: the hexes
// with x >= at get their own copies of the plane's vertices with 0 < y < depth (appended after the
// grid's vertices, in grid vertex order). The mouth y = 0 stays glued: its nz + 1 vertices have
// hexes in two separate fans and its nz edges lie in two hexes that share no face. The tip
// y = depth is an ordinary crack front when depth < ny, a second glued mouth when depth == ny.
// Throws std::invalid_argument unless 0 < at < nx and 2 <= depth <= ny.
HexMesh make_slit_grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz, std::uint32_t at, std::uint32_t depth);

}  // namespace hexproof::generators
