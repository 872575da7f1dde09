// Everything [Xu18] builds on the sheets of a base complex, under one definition profile:
// side patches, relations (p, I), the enhanced adjacency matrix, candidate covers and the main
// sheets. See docs/definitions.md ("Sheets", "Matrix profiles") for every choice.
#pragma once

#include <concepts>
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

// Written once over the id types (see BlockClasses): `SheetDecomposition` for the sheets of a
// base complex, `ChordDecomposition` for the chords of a dual surface's 2D base complex. The
// relations, matrix and main selection are generic over classes: their class indices are this
// object's ClassIds, their cell indices its CellIds and their side indices its SideIds.
template <class Ids>
class ClassDecomposition {
 public:
  using Classes = BlockClasses<Ids>;
  using ClassId = typename Ids::ClassId;
  using SideId = typename Ids::SideId;
  using Relations = ClassRelations<Ids>;
  using Relation = ClassRelation<ClassId>;
  using Matrix = ComplexityMatrix<Ids>;
  using Metrics = SubsetMetrics<Ids>;
  using Main = MainSelection<Ids>;

  // Any block complex whose ids are those of Ids: a BaseComplex's cell view for sheets, a
  // QuadBaseComplex's for chords. Keeps no reference to the complex.
  ClassDecomposition(const detail::CellComplexView& complex, MetricProfile profile);
  ClassDecomposition(const BaseComplex& bc, MetricProfile profile)
    requires std::same_as<Ids, SheetIds>
      : ClassDecomposition(bc.cell_view(), profile) {}

  MetricProfile profile() const { return profile_; }
  const Classes& sheets() const { return sheets_; }
  // Side patches of class s under the profile (paper: no link of the sheet; xu2018-code: on
  // the mesh boundary or facing a component outside the sheet), increasing.
  IdSpan<SideId> side_patches(ClassId s) const { return IdSpan<SideId>(sides_[s.value]); }
  // Per class, its cells (increasing, raw CellIds): the rows the relations were built from.
  const detail::Csr<std::uint32_t>& sheet_components() const { return components_; }
  const Relations& relations() const { return matrix_->relations(); }
  const Matrix& matrix() const { return *matrix_; }
  const Main& main() const { return main_; }
  // The main classes (main().main), increasing.
  std::span<const ClassId> main_classes() const { return main_.main; }

 private:
  MetricProfile profile_;
  Classes sheets_;
  detail::Csr<std::uint32_t> components_, sides_, component_neighbours_, patch_components_;
  std::optional<Matrix> matrix_;  // owns the relations
  Main main_;
};

using SheetDecomposition = ClassDecomposition<SheetIds>;
using ChordDecomposition = ClassDecomposition<ChordIds>;
extern template class ClassDecomposition<SheetIds>;
extern template class ClassDecomposition<ChordIds>;

}  // namespace hexproof
