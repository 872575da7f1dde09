// Relations between two classes of a decomposition ([Xu18] §4.3): sheets of a base
// complex, or chords of a dual surface. Two classes intersect when they share a cell (a
// component they both pass through) and are adjacent when they share a side (a side patch);
// both makes the relation hybrid. The routine is generic: cells, sides and the cell
// neighbourhood are given as CSR lists, and the id spaces as a ClassIds (SheetIds, ChordIds).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/class_ids.h"
#include "reference/mesh/ids.h"

namespace hexproof {

enum class RelationKind { kAdjacent, kIntersecting, kHybrid };
const char* relation_kind_name(RelationKind k);

template <class ClassId>
struct ClassRelation {
  ClassId a, b;                    // a < b
  std::uint32_t shared_cells = 0;  // cells both pass through
  std::uint32_t groups = 0;        // I: connected groups of shared cells (through cell neighbours)
  std::uint32_t shared_sides = 0;  // |dA ∩ dB|
  RelationKind kind = RelationKind::kAdjacent;
};

// The relations among the classes of one decomposition. A relation is named by its index in
// list() (the "relation index" every accessor below and ComplexityMatrix take), classes, cells
// and sides by the ids of `Ids`.
template <class Ids>
class ClassRelations {
 public:
  using ClassId = typename Ids::ClassId;
  using CellId = typename Ids::CellId;
  using SideId = typename Ids::SideId;
  using Relation = ClassRelation<ClassId>;

  // `class_cells` and `class_sides` list, per class, increasing raw cell and side ids;
  // `cell_neighbours` lists, per cell, the cells it touches (through a patch). Sides flagged in
  // `weak_sides` (may be empty) are counted in shared_sides but do not make two classes
  // adjacent on their own (the released code's rule for patches on the mesh boundary).
  static ClassRelations build(const detail::Csr<std::uint32_t>& class_cells,
                              const detail::Csr<std::uint32_t>& class_sides,
                              const detail::Csr<std::uint32_t>& cell_neighbours,
                              const std::vector<std::uint8_t>& weak_sides = {});

  // Classes given to build (the rows of class_cells).
  std::size_t class_count() const { return neighbours_.size(); }
  // Every relation, sorted by (a, b).
  std::span<const Relation> list() const { return list_; }
  // Relation index r must be smaller than list().size(), class c smaller than class_count();
  // neither is checked (they come from this object).
  // The sides (cells) both classes of relation r hold, increasing.
  IdSpan<SideId> shared_side_ids(std::uint32_t r) const { return IdSpan<SideId>(shared_side_items_[r]); }
  IdSpan<CellId> shared_cell_ids(std::uint32_t r) const { return IdSpan<CellId>(shared_cell_items_[r]); }
  // The classes related to c (increasing), and aligned with them the index of each relation.
  IdSpan<ClassId> neighbours(ClassId c) const { return IdSpan<ClassId>(neighbours_[c.value]); }
  std::span<const std::uint32_t> neighbour_relations(ClassId c) const { return neighbour_relation_[c.value]; }

  // Index in list() of the relation between a and b (either order), or kNone when they are
  // unrelated, equal, or a is not a class of this object.
  std::uint32_t find(ClassId a, ClassId b) const;

 private:
  std::vector<Relation> list_;
  detail::Csr<std::uint32_t> shared_side_items_, shared_cell_items_;
  detail::Csr<std::uint32_t> neighbours_, neighbour_relation_;
};

using SheetRelations = ClassRelations<SheetIds>;
using ChordRelations = ClassRelations<ChordIds>;
extern template class ClassRelations<SheetIds>;
extern template class ClassRelations<ChordIds>;

}  // namespace hexproof
