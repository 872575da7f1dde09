// Everything [Xu18] builds on the sheets of a base complex, under one definition profile:
// side patches, relations (p, I), the enhanced adjacency matrix, candidate covers and the main
// sheets. See docs/definitions.md ("Sheets", "Matrix profiles") for every choice.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "reference/base_complex/base_complex.h"
#include "reference/common/csr.h"
#include "reference/main_sheets/main_selection.h"
#include "reference/matrix/complexity_matrix.h"
#include "reference/relations/class_relations.h"
#include "reference/sheets/base_complex_sheets.h"

namespace hexproof {

class SheetDecomposition {
 public:
  // Any block complex: base-complex sheets in 3D, chords of a dual surface in 2D.
  SheetDecomposition(const detail::CellComplexView& complex, MetricProfile profile);
  SheetDecomposition(const BaseComplex& bc, MetricProfile profile) : SheetDecomposition(bc.cell_view(), profile) {}

  MetricProfile profile() const { return profile_; }
  const BaseComplexSheets& sheets() const { return sheets_; }
  // Side patches under the profile (paper: no link of the sheet; xu2018-code: on the mesh
  // boundary or facing a component outside the sheet).
  std::span<const std::uint32_t> side_patches(std::uint32_t s) const { return sides_[s]; }
  const detail::Csr<std::uint32_t>& sheet_components() const { return components_; }
  const ClassRelations& relations() const { return matrix_->relations(); }
  const ComplexityMatrix& matrix() const { return *matrix_; }
  const MainSelection& main() const { return main_; }

 private:
  MetricProfile profile_;
  BaseComplexSheets sheets_;
  detail::Csr<std::uint32_t> components_, sides_, component_neighbours_, patch_components_;
  std::optional<ComplexityMatrix> matrix_;  // owns the relations
  MainSelection main_;
};

}  // namespace hexproof
