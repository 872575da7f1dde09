// Base-complex sheets ([Xu18] §3.1): classes of parallel base-complex links. Within a
// component, the links of one parameter direction are parallel (opposite sides of its 4-sided
// patches, closed by transitivity); shared links carry the class from component to component.
//
// Working with (component, direction) slots is the relaxation the paper asks for: when a sheet
// returns to a component it has visited, it does so through another direction of that
// component, and the links of the earlier visit never take part in the parallel test of the
// later one. A sheet visiting a component through 2 (3) directions makes a 2- (3-)intersection.
//
// The same routine gives the chords of a dual surface from its 2D base complex (2D components,
// 2D links that are also the sides): `BlockClasses` is written once over the id types, and
// `BaseComplexSheets` / `QuadChords` name its two uses.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/cell_complex_view.h"
#include "reference/common/csr.h"
#include "reference/common/parallel_classes.h"
#include "reference/mesh/class_ids.h"
#include "reference/mesh/ids.h"

namespace hexproof {

// The id spaces of a use (SheetIds, ChordIds) are in reference/mesh/class_ids.h.

// One visit of a class to a cell.
template <class CellId>
struct ClassVisit {
  CellId component;
  std::uint32_t multiplicity;  // directions of the cell that belong to the class (1..3)
};
using SheetVisit = ClassVisit<ComponentId>;
using ChordVisit = ClassVisit<QuadComponentId>;

template <class Ids>
class BlockClasses {
 public:
  using ClassId = typename Ids::ClassId;
  using CellId = typename Ids::CellId;
  using ElementId = typename Ids::ElementId;
  using SideId = typename Ids::SideId;
  using Visit = ClassVisit<CellId>;

  // The classes of `complex`, numbered by their smallest element. The view's ids must be those
  // of the Ids spaces (a BaseComplex's view for sheets, a QuadBaseComplex's for chords).
  static BlockClasses build(const detail::CellComplexView& complex);

  // Every accessor below takes an id of this object's own spaces, smaller than its count: the
  // ids are not checked (they come from this object or from the complex it was built on).
  std::size_t sheet_count() const { return classes_.class_count; }
  IdRange<ClassId> sheet_ids() const { return id_range<ClassId>(sheet_count()); }
  // Cells of the class, increasing, with multiplicity.
  std::span<const Visit> visits(ClassId s) const { return visits_[s.value]; }
  // Cells of the class, increasing.
  IdSpan<CellId> components(ClassId s) const { return IdSpan<CellId>(components_[s.value]); }
  // Elements of the class, increasing.
  IdSpan<ElementId> links(ClassId s) const { return IdSpan<ElementId>(classes_.class_elements[s.value]); }
  // Sides of its cells that contain none of its elements, increasing.
  IdSpan<SideId> side_patches(ClassId s) const { return IdSpan<SideId>(side_patches_[s.value]); }
  // Cells the class visits through exactly 2 (3) directions: its 2- (3-)intersections.
  std::uint32_t i2(ClassId s) const { return i2_[s.value]; }
  std::uint32_t i3(ClassId s) const { return i3_[s.value]; }
  bool simple(ClassId s) const { return i2(s) == 0 && i3(s) == 0; }
  // Class of direction d (0..2) of cell c; invalid for a direction without elements.
  ClassId sheet_of(CellId c, std::uint32_t d) const { return ClassId(classes_.class_of_slot[3 * c.value + d]); }
  // Class of an element; invalid for an element in no class.
  ClassId sheet_of_link(ElementId l) const { return ClassId(classes_.class_of_element[l.value]); }

 private:
  detail::ParallelClasses classes_;
  detail::Csr<Visit> visits_;
  detail::Csr<std::uint32_t> components_, side_patches_;
  std::vector<std::uint32_t> i2_, i3_;
};

using BaseComplexSheets = BlockClasses<SheetIds>;
using QuadChords = BlockClasses<ChordIds>;
extern template class BlockClasses<SheetIds>;
extern template class BlockClasses<ChordIds>;

}  // namespace hexproof
