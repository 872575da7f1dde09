// The parametric block behind each base-complex component, seen from inside: its block corners,
// block edges and block faces as *occurrences*, counted per hex corner, hex edge and hex face,
// so that a block glued to itself (two of its corners on one vertex, two block edges on one
// link, two block faces on one patch) still shows 8 corners, 12 edges and 6 faces
// (docs/definitions.md, "Base complex", block corners versus distinct corner vertices).
//
// - block corner: a corner (hex, local vertex) of the component whose three hex faces there are
//   all complex faces;
// - block face: the complex half-faces of the component joined across the non-complex faces
//   of its hexes (the component's boundary as walked from inside); it lies in one patch;
// - block edge: the (hex, local edge) slots on a link whose two hex faces are complex, joined
//   along the link through non-complex hex faces; it lies on one link, between two block faces.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"
#include "reference/common/sparse_id_map.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof {

// One block edge of a component (public: BaseComplex::block_edges hands them out).
struct BlockEdge {
  std::uint32_t link = 0;
  std::uint32_t direction = 0;               // component direction it runs along
  std::array<std::uint32_t, 2> faces = {};   // block faces on its two sides (ids of face_patch)
};

}  // namespace hexproof

namespace hexproof::detail {

struct BlockOccurrences {
  Csr<BlockEdge> edges;                 // per component, by link then by first hex slot
  Csr<std::uint32_t> faces;             // per component: its block faces, increasing
  std::vector<std::uint32_t> face_patch;  // block face -> patch
  Csr<VertexId> corners;                // per component: the vertex of each block corner, sorted
};

// Inputs are the base complex's fine-level maps (kNone where not a member).
struct BlockInputs {
  std::span<const std::uint8_t> face_in_complex;
  const SparseIdMap& link_of_edge;
  const SparseIdMap& patch_of_face;
  std::span<const std::uint32_t> component_of_hex;
  std::span<const std::uint32_t> direction_of_slot;  // 3 per hex
  std::size_t component_count = 0;
};

BlockOccurrences find_block_occurrences(const Topology& topo, const BlockInputs& in);

}  // namespace hexproof::detail
