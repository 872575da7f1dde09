// Shrinking a mesh itself, after its recipe can shrink no further (crosscheck and fuzz): drop
// hexes, in halves then quarters and so on down to single hexes (delta debugging), keeping a
// smaller mesh whenever it is still a fair input and still fails the same way.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::properties {

// The hexes flagged in `keep`, with the vertices they use renumbered in their old order.
HexMesh sub_mesh(const HexMesh& mesh, const std::vector<std::uint8_t>& keep);

// Whether `mesh` is a fair shrunk input: at least one hex, connected through faces, and no
// defect that `original` does not have (every failed check of the validator failed on
// `original` too, and it is analysable when `original` is).
bool fair_sub_mesh(const HexMesh& mesh, const HexMesh& original);

struct HexShrinkResult {
  HexMesh mesh;
  std::size_t runs = 0;     // calls of `still_fails`
  std::size_t dropped = 0;  // hexes dropped
};

// Drops hexes of `mesh` while fair_sub_mesh holds and `still_fails` says the failure persists,
// calling `still_fails` at most `max_runs` times. Returns the smallest mesh kept.
HexShrinkResult shrink_hexes(const HexMesh& mesh, const std::function<bool(const HexMesh&)>& still_fails,
                             std::size_t max_runs);

}  // namespace hexproof::properties
