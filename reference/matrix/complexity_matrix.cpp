#include "reference/matrix/complexity_matrix.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof {

const char* profile_name(MetricProfile p) { return p == MetricProfile::kPaper ? "paper" : "xu2018-code"; }

double entry_value(RelationKind kind, double p, std::uint32_t groups) {
  const double I = groups;
  switch (kind) {
    case RelationKind::kAdjacent:
      return p;
    case RelationKind::kIntersecting:
      return I;
    case RelationKind::kHybrid:
      return (p + 1) * I;
  }
  return 0;
}

MetricProfile profile_from_name(const std::string& name) {
  if (name == "paper") return MetricProfile::kPaper;
  if (name == "xu2018-code") return MetricProfile::kXu2018Code;
  throw UsageError("unknown profile '" + name + "' (expected paper or xu2018-code)");
}

template <class Ids>
ComplexityMatrix<Ids>::ComplexityMatrix(MatrixInput<Ids> input, MetricProfile profile)
    : relations_(std::move(input.relations)), i2_(std::move(input.i2)), i3_(std::move(input.i3)), profile_(profile) {
  const std::size_t n = relations_.class_count();
  if (input.class_cells.size() != n || input.class_sides.size() != n || i2_.size() != n || i3_.size() != n) {
    throw UsageError("ComplexityMatrix: the per-class lists do not match the relations' class count");
  }
  const auto list = relations_.list();
  p_.resize(list.size());
  value_.resize(list.size());
  std::vector<std::uint32_t> cells;
  for (std::uint32_t r = 0; r < list.size(); ++r) {
    const auto& x = list[r];
    double p = 0;
    if (profile_ == MetricProfile::kPaper) {
      const double denom = static_cast<double>(input.class_sides[x.a.value].size() + input.class_sides[x.b.value].size());
      p = denom > 0 ? x.shared_sides / denom : 0.0;
    } else {
      cells.clear();
      for (std::uint32_t side : relations_.shared_side_ids(r).raw()) {
        for (std::uint32_t c : input.side_cells[side]) cells.push_back(c);
      }
      std::sort(cells.begin(), cells.end());
      cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
      const double denom = static_cast<double>(input.class_cells[x.a.value].size() + input.class_cells[x.b.value].size());
      p = denom > 0 ? static_cast<double>(cells.size()) / denom : 0.0;
    }
    p_[r] = p;
    value_[r] = entry_value(x.kind, p, x.groups);
  }
}

template <class Ids>
double ComplexityMatrix<Ids>::entry(ClassId i, ClassId j) const {
  const std::uint32_t r = relations_.find(i, j);
  return r == kNone ? 0.0 : value_[r];
}

template <class Ids>
double ComplexityMatrix<Ids>::score(std::span<const ClassId> members) const {
  if (members.empty()) return 0;
  std::vector<std::uint32_t> sorted;
  sorted.reserve(members.size());
  for (ClassId c : members) sorted.push_back(c.value);
  std::sort(sorted.begin(), sorted.end());
  // Membership as a flag per class (a candidate holds a large share of the classes, so this is
  // cheaper than a search per neighbour); the sum runs in the same order as before.
  std::vector<std::uint8_t> member(relations_.class_count(), 0);
  for (std::uint32_t a : sorted) {
    if (a < member.size()) member[a] = 1;
  }
  double sum = 0;
  for (std::uint32_t a : sorted) {
    if (a >= member.size()) continue;
    const auto nb = relations_.neighbours(ClassId(a)).raw();
    const auto idx = relations_.neighbour_relations(ClassId(a));
    for (std::size_t k = 0; k < nb.size(); ++k) {
      if (nb[k] > a && member[nb[k]]) sum += 2 * value_[idx[k]] * value_[idx[k]];
    }
  }
  return std::sqrt(sum) / static_cast<double>(sorted.size());
}

template <class Ids>
SubsetMetrics<Ids> ComplexityMatrix<Ids>::evaluate(std::span<const ClassId> members) const {
  Metrics m;
  m.members.assign(members.begin(), members.end());
  std::sort(m.members.begin(), m.members.end());
  double off = 0, diag = 0;
  m.diagonal.resize(m.members.size());
  for (std::size_t i = 0; i < m.members.size(); ++i) {
    const ClassId a = m.members[i];
    const auto nb = relations_.neighbours(a);
    const auto idx = relations_.neighbour_relations(a);
    double row_sum = 0;
    std::size_t nonzero = 0;
    for (std::size_t k = 0; k < nb.size(); ++k) {
      if (!std::binary_search(m.members.begin(), m.members.end(), nb[k])) continue;
      const double v = value_[idx[k]];
      off += v * v;
      if (v != 0) {
        row_sum += std::abs(v);
        ++nonzero;
      }
    }
    double c;
    if (profile_ == MetricProfile::kPaper) {
      const double mean = nonzero ? row_sum / static_cast<double>(nonzero) : 0.0;
      const double three = i3(a);
      c = mean + i2(a) + (three + 1) * (three + 1);
    } else {
      c = row_sum;
    }
    m.diagonal[i] = c;
    diag += c * c;
  }
  m.off_diagonal_frobenius = std::sqrt(off);
  m.frobenius = std::sqrt(off + diag);
  m.score = m.members.empty() ? 0.0 : m.off_diagonal_frobenius / static_cast<double>(m.members.size());
  return m;
}

template class ComplexityMatrix<SheetIds>;
template class ComplexityMatrix<ChordIds>;

}  // namespace hexproof
