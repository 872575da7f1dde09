// Geometric changes that leave the structure alone: random jitter that keeps every hex
// untangled, and mirroring (with each hex renumbered so it stays positively oriented).
#pragma once

#include <cstdint>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// Moves each vertex by a random vector of length up to `amplitude` times the shortest edge at
// it; a move that would make some corner determinant of a hex at the vertex non-positive is
// halved, up to 8 times, then dropped. Same seed, same result.
HexMesh perturb(const HexMesh& mesh, double amplitude, std::uint64_t seed);

// Reflects the mesh in the plane `axis` = 0 (x), 1 (y) or 2 (z) through the origin; each hex is
// renumbered (corners swapped across its local x axis) so that it stays positively oriented.
HexMesh mirror(const HexMesh& mesh, int axis);

}  // namespace hexproof::generators
