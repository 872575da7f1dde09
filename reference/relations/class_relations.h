// Relations between two classes of a decomposition ([Xu18] §4.3): sheets of a base
// complex, or chords of a dual surface. Two classes intersect when they share a cell (a
// component they both pass through) and are adjacent when they share a side (a side patch);
// both makes the relation hybrid. The routine is generic: cells, sides and the cell
// neighbourhood are given as CSR lists.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"

namespace hexproof {

enum class RelationKind { kAdjacent, kIntersecting, kHybrid };
const char* relation_kind_name(RelationKind k);

struct ClassRelation {
  std::uint32_t a = 0, b = 0;      // a < b
  std::uint32_t shared_cells = 0;  // cells both pass through
  std::uint32_t groups = 0;        // I: connected groups of shared cells (through cell neighbours)
  std::uint32_t shared_sides = 0;  // |dA ∩ dB|
  RelationKind kind = RelationKind::kAdjacent;
};

struct ClassRelations {
  std::vector<ClassRelation> list;               // sorted by (a, b)
  detail::Csr<std::uint32_t> shared_side_items;  // per relation, the shared sides (increasing)
  detail::Csr<std::uint32_t> shared_cell_items;  // per relation, the shared cells (increasing)
  // Per class, its related classes (increasing) and the index of each relation in `list`.
  detail::Csr<std::uint32_t> neighbours, neighbour_relation;

  // Index in `list` of the relation between a and b, or kNone.
  std::uint32_t find(std::uint32_t a, std::uint32_t b) const;
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
};

// `class_cells` and `class_sides` list, per class, increasing cell and side ids;
// `cell_neighbours` lists, per cell, the cells it touches (through a patch). Sides flagged in
// `weak_sides` (may be empty) are counted in shared_sides but do not make two classes
// adjacent on their own (the released code's rule for patches on the mesh boundary).
ClassRelations class_relations(const detail::Csr<std::uint32_t>& class_cells,
                               const detail::Csr<std::uint32_t>& class_sides,
                               const detail::Csr<std::uint32_t>& cell_neighbours,
                               const std::vector<std::uint8_t>& weak_sides = {});

}  // namespace hexproof
