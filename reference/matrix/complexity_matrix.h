// The enhanced adjacency matrix M of a decomposition and its complexity metric ([Xu18]
// section 4.4), under a named definition profile (docs/definitions.md, "Matrix profiles"):
//
// Both        m_ij by the relation's kind: adjacent p, intersecting I, hybrid (p + 1) I.
// paper        p counted in shared side patches over |dS_i| + |dS_j| (side patches);
//              c_i  = mean of the nonzero off-diagonal entries of row i + I2 + (I3 + 1)^2.
// xu2018-code  p counted in component cells: the components on either side of all shared side
//              patches (boundary ones included) over the two sheets' component counts; a pair
//              sharing components and only boundary side patches is intersecting, so its entry
//              is I although p > 0; c_i  = sum of |m_ij| over the row.
// Both: complexity ||M||_F, and candidate sets ranked by ||M - diag(M)||_F / |set|.
// Rows of a subset's matrix only see the subset: c_i depends on which classes are in it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reference/common/csr.h"
#include "reference/relations/class_relations.h"

namespace hexproof {

enum class MetricProfile { kPaper, kXu2018Code };
const char* profile_name(MetricProfile p);
// m_ij of one relation from its kind, p and I (the same rule in both profiles).
double entry_value(RelationKind kind, double p, std::uint32_t groups);
// "paper" or "xu2018-code"; throws UsageError (a std::invalid_argument) otherwise.
MetricProfile profile_from_name(const std::string& name);

// What a matrix is built from. The matrix takes over the relations and the per-class counts;
// the three lists (rows of raw ids of Ids' spaces) are only read while it is built, so the
// matrix never points into them.
template <class Ids>
struct MatrixInput {
  ClassRelations<Ids> relations;
  const detail::Csr<std::uint32_t>& class_cells;  // per class, its cells
  const detail::Csr<std::uint32_t>& class_sides;  // per class, its side patches
  const detail::Csr<std::uint32_t>& side_cells;   // per side patch, the cells on either side (xu2018-code)
  std::vector<std::uint32_t> i2, i3;              // per class
};

template <class Ids>
struct SubsetMetrics {
  std::vector<typename Ids::ClassId> members;  // increasing
  std::vector<double> diagonal;                // c_i, aligned with members
  double frobenius = 0;                        // ||M||_F
  double off_diagonal_frobenius = 0;           // ||M - diag(M)||_F
  double score = 0;                            // ||M - diag(M)||_F / |members|
};

// The matrix of one decomposition's classes: `ComplexityMatrix<SheetIds>` is indexed by
// SheetId, `ComplexityMatrix<ChordIds>` by ChordId.
template <class Ids>
class ComplexityMatrix {
 public:
  using ClassId = typename Ids::ClassId;
  using Relations = ClassRelations<Ids>;
  using Metrics = SubsetMetrics<Ids>;

  // Throws UsageError (a std::invalid_argument) when the per-class lists (class_cells, class_sides, i2, i3) do
  // not all have one row per class of the relations.
  ComplexityMatrix(MatrixInput<Ids> input, MetricProfile profile);

  MetricProfile profile() const { return profile_; }
  std::size_t size() const { return i2_.size(); }
  IdRange<ClassId> classes() const { return id_range<ClassId>(size()); }
  // Per relation index (of relations().list()): p and m_ij.
  double p(std::uint32_t relation) const { return p_[relation]; }
  double value(std::uint32_t relation) const { return value_[relation]; }
  // m_ij for any two classes (0 when unrelated or i == j).
  double entry(ClassId i, ClassId j) const;
  const Relations& relations() const { return relations_; }
  // Classes below size(), unchecked.
  std::uint32_t i2(ClassId c) const { return i2_[c.value]; }
  std::uint32_t i3(ClassId c) const { return i3_[c.value]; }

  // The matrix restricted to `members` (any order, no duplicates).
  Metrics evaluate(std::span<const ClassId> members) const;
  // Score only (what the candidate ranking needs), without the diagonal.
  double score(std::span<const ClassId> members) const;

 private:
  Relations relations_;
  std::vector<std::uint32_t> i2_, i3_;
  MetricProfile profile_;
  std::vector<double> p_, value_;
};

using SheetMatrix = ComplexityMatrix<SheetIds>;
using ChordMatrix = ComplexityMatrix<ChordIds>;
extern template class ComplexityMatrix<SheetIds>;
extern template class ComplexityMatrix<ChordIds>;

}  // namespace hexproof
