// Renumbering a mesh without changing it: a random permutation of vertex ids and of hex ids,
// and for each hex one of the 24 orientation-preserving renumberings of its corners. Every
// structural answer hexproof gives must survive this unchanged up to ids.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// The 24 rotations of the reference cube as corner permutations: renumbered[i] = old[p[i]].
const std::array<std::array<std::uint8_t, 8>, 24>& cube_rotations();

struct Relabelling {
  std::vector<std::uint32_t> new_vertex_of;  // old vertex id -> new id
  std::vector<std::uint32_t> new_hex_of;     // old hex id -> new id
  std::vector<std::uint8_t> rotation_of;     // new hex id -> index into cube_rotations()
};

// Applies a relabelling drawn from `seed` (same seed, same result on every platform).
HexMesh relabel(const HexMesh& mesh, std::uint64_t seed, Relabelling* used = nullptr);

}  // namespace hexproof::generators
