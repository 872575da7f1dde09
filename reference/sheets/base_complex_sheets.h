// Base-complex sheets ([Xu18] §3.1): classes of parallel base-complex links. Within a
// component, the links of one parameter direction are parallel (opposite sides of its 4-sided
// patches, closed by transitivity); shared links carry the class from component to component.
//
// Working with (component, direction) slots is the relaxation the paper asks for: when a sheet
// returns to a component it has visited, it does so through another direction of that
// component, and the links of the earlier visit never take part in the parallel test of the
// later one. A sheet visiting a component through 2 (3) directions makes a 2- (3-)intersection.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/base_complex/base_complex.h"
#include "reference/common/cell_complex_view.h"
#include "reference/common/csr.h"
#include "reference/common/parallel_classes.h"

namespace hexproof {

struct SheetVisit {
  std::uint32_t component;
  std::uint32_t multiplicity;  // directions of the component that belong to the sheet (1..3)
};

class BaseComplexSheets {
 public:
  static BaseComplexSheets build(const detail::CellComplexView& complex);
  static BaseComplexSheets build(const BaseComplex& bc) { return build(bc.cell_view()); }

  std::size_t sheet_count() const { return classes_.class_count; }
  // Components of the sheet, increasing, with multiplicity.
  std::span<const SheetVisit> visits(std::uint32_t s) const { return visits_[s]; }
  std::span<const std::uint32_t> components(std::uint32_t s) const { return components_[s]; }
  std::span<const std::uint32_t> links(std::uint32_t s) const { return classes_.class_elements[s]; }
  // Patches of its components that contain none of its links, increasing.
  std::span<const std::uint32_t> side_patches(std::uint32_t s) const { return side_patches_[s]; }
  std::uint32_t i2(std::uint32_t s) const { return i2_[s]; }
  std::uint32_t i3(std::uint32_t s) const { return i3_[s]; }
  bool simple(std::uint32_t s) const { return i2_[s] == 0 && i3_[s] == 0; }
  // Sheet of direction d of component c (kNone for a direction without links).
  std::uint32_t sheet_of(std::uint32_t c, std::uint32_t d) const { return classes_.class_of_slot[3 * c + d]; }
  std::uint32_t sheet_of_link(std::uint32_t l) const { return classes_.class_of_element[l]; }

  static constexpr std::uint32_t kNone = detail::ParallelClasses::kNone;

 private:
  detail::ParallelClasses classes_;
  detail::Csr<SheetVisit> visits_;
  detail::Csr<std::uint32_t> components_, side_patches_;
  std::vector<std::uint32_t> i2_, i3_;
};

}  // namespace hexproof
