// ComplexityMatrix on a hand-built three-class example, in both profiles: p, m_ij, the diagonal
// c_i, ||M||_F, ||M - diag(M)||_F and the score, for the whole set and for subsets.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "reference/matrix/complexity_matrix.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

constexpr double kEps = 1e-12;
using Rows = std::initializer_list<std::initializer_list<std::uint32_t>>;

Csr<std::uint32_t> csr(Rows rows) {
  Csr<std::uint32_t> c;
  for (const auto& r : rows) {
    for (std::uint32_t x : r) c.push_row_item(x);
    c.close_row();
  }
  return c;
}

// Sheet ids from integers.
std::vector<SheetId> sheets(std::initializer_list<std::uint32_t> raw) {
  std::vector<SheetId> out;
  for (std::uint32_t s : raw) out.emplace_back(s);
  return out;
}

// Lists owned here; the matrix copies the relations and reads the lists while it is built.
// Ids: the id spaces the matrix numbers its classes by.
template <class Ids>
struct ExampleOf {
  Csr<std::uint32_t> class_cells, class_sides, side_cells, cell_neighbours;
  std::vector<std::uint8_t> weak;
  std::vector<std::uint32_t> i2, i3;
  ClassRelations<Ids> relations;

  void relate() { relations = ClassRelations<Ids>::build(class_cells, class_sides, cell_neighbours, weak); }
  ComplexityMatrix<Ids> matrix(MetricProfile profile) const {
    return ComplexityMatrix<Ids>(MatrixInput<Ids>{relations, class_cells, class_sides, side_cells, i2, i3}, profile);
  }
};
using Example = ExampleOf<SheetIds>;

// Cells 0..5 (neighbours 0-1, 1-2, 2-3), sides 0..4:
//   class 0: cells {0, 1}     sides {0, 1}      I2 = 0, I3 = 0
//   class 1: cells {1, 3, 5}  sides {1, 2, 3}   I2 = 1, I3 = 0
//   class 2: cells {3, 5}     sides {0, 4}      I2 = 0, I3 = 1
// Side cells: 0 {0, 3}, 1 {1, 2}, 2 {3}, 3 {5}, 4 {4}.
// Relations: 0-1 hybrid (cell 1, side 1, I = 1), 0-2 adjacent (side 0), 1-2 intersecting (cells
// 3 and 5, not neighbours: I = 2).
template <class Ids = SheetIds>
ExampleOf<Ids> three_classes() {
  ExampleOf<Ids> e;
  e.class_cells = csr({{0, 1}, {1, 3, 5}, {3, 5}});
  e.class_sides = csr({{0, 1}, {1, 2, 3}, {0, 4}});
  e.side_cells = csr({{0, 3}, {1, 2}, {3}, {5}, {4}});
  e.cell_neighbours = csr({{1}, {0, 2}, {1, 3}, {2}, {}, {}});
  e.i2 = {0, 1, 0};
  e.i3 = {0, 0, 1};
  e.relate();
  return e;
}

TEST(ComplexityMatrix, EntryValueOfEachKind) {
  EXPECT_DOUBLE_EQ(entry_value(RelationKind::kAdjacent, 0.3, 5), 0.3);      // p
  EXPECT_DOUBLE_EQ(entry_value(RelationKind::kIntersecting, 0.3, 2), 2.0);  // I, p ignored
  EXPECT_DOUBLE_EQ(entry_value(RelationKind::kHybrid, 0.5, 2), 3.0);        // (p + 1) I
  EXPECT_DOUBLE_EQ(entry_value(RelationKind::kHybrid, 0.0, 1), 1.0);
}

TEST(ComplexityMatrix, ProfileNames) {
  EXPECT_STREQ(profile_name(MetricProfile::kPaper), "paper");
  EXPECT_STREQ(profile_name(MetricProfile::kXu2018Code), "xu2018-code");
  EXPECT_EQ(profile_from_name("paper"), MetricProfile::kPaper);
  EXPECT_EQ(profile_from_name("xu2018-code"), MetricProfile::kXu2018Code);
  EXPECT_THROW(profile_from_name("Paper"), std::invalid_argument);
  EXPECT_THROW(profile_from_name(""), std::invalid_argument);
}

TEST(ComplexityMatrix, ExampleRelations) {
  const Example e = three_classes();
  ASSERT_EQ(e.relations.list().size(), 3u);
  EXPECT_EQ(e.relations.list()[0].kind, RelationKind::kHybrid);
  EXPECT_EQ(e.relations.list()[1].kind, RelationKind::kAdjacent);
  EXPECT_EQ(e.relations.list()[2].kind, RelationKind::kIntersecting);
  EXPECT_EQ(e.relations.list()[2].groups, 2u);
}

TEST(ComplexityMatrix, PaperProfileEntries) {
  const Example e = three_classes();
  const SheetMatrix m = e.matrix(MetricProfile::kPaper);
  EXPECT_EQ(m.size(), 3u);
  EXPECT_EQ(m.profile(), MetricProfile::kPaper);
  // p = shared sides / (sides of a + sides of b).
  EXPECT_NEAR(m.p(0), 1.0 / 5, kEps);   // 0-1: 1 / (2 + 3)
  EXPECT_NEAR(m.p(1), 1.0 / 4, kEps);   // 0-2: 1 / (2 + 2)
  EXPECT_NEAR(m.p(2), 0.0, kEps);       // 1-2: no shared side
  EXPECT_NEAR(m.value(0), 1.2, kEps);   // (0.2 + 1) * 1
  EXPECT_NEAR(m.value(1), 0.25, kEps);  // p
  EXPECT_NEAR(m.value(2), 2.0, kEps);   // I
  EXPECT_NEAR(m.entry(SheetId(1), SheetId(0)), 1.2, kEps);
  EXPECT_NEAR(m.entry(SheetId(0), SheetId(2)), 0.25, kEps);
  EXPECT_NEAR(m.entry(SheetId(2), SheetId(1)), 2.0, kEps);
  EXPECT_EQ(m.entry(SheetId(1), SheetId(1)), 0.0);
}

TEST(ComplexityMatrix, PaperProfileWholeSet) {
  const Example e = three_classes();
  const SheetMatrix m = e.matrix(MetricProfile::kPaper);
  const std::vector<SheetId> all = sheets({2, 0, 1});
  const SubsetMetrics<SheetIds> s = m.evaluate(all);
  EXPECT_EQ(s.members, sheets({0, 1, 2}));
  ASSERT_EQ(s.diagonal.size(), 3u);
  // c_i = mean of the row's nonzero entries + I2 + (I3 + 1)^2.
  EXPECT_NEAR(s.diagonal[0], (1.2 + 0.25) / 2 + 0 + 1, kEps);  // 1.725
  EXPECT_NEAR(s.diagonal[1], (1.2 + 2.0) / 2 + 1 + 1, kEps);   // 3.6
  EXPECT_NEAR(s.diagonal[2], (0.25 + 2.0) / 2 + 0 + 4, kEps);  // 5.125
  // Off the diagonal each entry appears twice: 2 (1.44 + 0.0625 + 4) = 11.005.
  EXPECT_NEAR(s.off_diagonal_frobenius, std::sqrt(11.005), kEps);
  // Plus 1.725^2 + 3.6^2 + 5.125^2 = 42.20125.
  EXPECT_NEAR(s.frobenius, std::sqrt(53.20625), kEps);
  EXPECT_NEAR(s.score, std::sqrt(11.005) / 3, kEps);
  EXPECT_NEAR(m.score(all), s.score, kEps);
}

TEST(ComplexityMatrix, Xu2018ProfileWholeSet) {
  const Example e = three_classes();
  const SheetMatrix m = e.matrix(MetricProfile::kXu2018Code);
  // p = cells on either side of the shared sides / (cells of a + cells of b).
  EXPECT_NEAR(m.p(0), 2.0 / 5, kEps);  // side 1: cells {1, 2}
  EXPECT_NEAR(m.p(1), 2.0 / 4, kEps);  // side 0: cells {0, 3}
  EXPECT_NEAR(m.p(2), 0.0, kEps);
  EXPECT_NEAR(m.value(0), 1.4, kEps);
  EXPECT_NEAR(m.value(1), 0.5, kEps);
  EXPECT_NEAR(m.value(2), 2.0, kEps);
  const std::vector<SheetId> all = sheets({0, 1, 2});
  const SubsetMetrics<SheetIds> s = m.evaluate(all);
  // c_i = sum of the row's absolute values.
  EXPECT_NEAR(s.diagonal[0], 1.9, kEps);
  EXPECT_NEAR(s.diagonal[1], 3.4, kEps);
  EXPECT_NEAR(s.diagonal[2], 2.5, kEps);
  EXPECT_NEAR(s.off_diagonal_frobenius, std::sqrt(2 * (1.96 + 0.25 + 4)), kEps);
  EXPECT_NEAR(s.frobenius, std::sqrt(12.42 + 3.61 + 11.56 + 6.25), kEps);
  EXPECT_NEAR(s.score, std::sqrt(12.42) / 3, kEps);
  EXPECT_NEAR(m.score(all), s.score, kEps);
}

TEST(ComplexityMatrix, SubsetRowsOnlySeeTheSubset) {
  const Example e = three_classes();
  const SheetMatrix paper = e.matrix(MetricProfile::kPaper);
  const std::vector<SheetId> pair = sheets({2, 0});
  SubsetMetrics<SheetIds> s = paper.evaluate(pair);
  EXPECT_EQ(s.members, sheets({0, 2}));
  // Rows see only the 0-2 entry 0.25.
  EXPECT_NEAR(s.diagonal[0], 0.25 + 0 + 1, kEps);
  EXPECT_NEAR(s.diagonal[1], 0.25 + 0 + 4, kEps);
  EXPECT_NEAR(s.off_diagonal_frobenius, std::sqrt(2 * 0.0625), kEps);
  EXPECT_NEAR(s.frobenius, std::sqrt(0.125 + 1.5625 + 18.0625), kEps);
  EXPECT_NEAR(s.score, std::sqrt(0.125) / 2, kEps);
  EXPECT_NEAR(paper.score(pair), s.score, kEps);

  const SheetMatrix xu = e.matrix(MetricProfile::kXu2018Code);
  s = xu.evaluate(pair);
  EXPECT_NEAR(s.diagonal[0], 0.5, kEps);
  EXPECT_NEAR(s.diagonal[1], 0.5, kEps);
  EXPECT_NEAR(s.off_diagonal_frobenius, std::sqrt(0.5), kEps);
  EXPECT_NEAR(s.frobenius, 1.0, kEps);
  EXPECT_NEAR(xu.score(pair), std::sqrt(0.5) / 2, kEps);
}

TEST(ComplexityMatrix, LoneClassAndEmptySet) {
  const Example e = three_classes();
  const SheetMatrix paper = e.matrix(MetricProfile::kPaper);
  const std::vector<SheetId> one = sheets({1});
  SubsetMetrics<SheetIds> s = paper.evaluate(one);
  // The mean of an empty row is 0: c = 0 + I2 + (I3 + 1)^2 = 2.
  EXPECT_NEAR(s.diagonal[0], 2.0, kEps);
  EXPECT_NEAR(s.frobenius, 2.0, kEps);
  EXPECT_EQ(s.off_diagonal_frobenius, 0.0);
  EXPECT_EQ(s.score, 0.0);
  const SheetMatrix xu = e.matrix(MetricProfile::kXu2018Code);
  EXPECT_EQ(xu.evaluate(one).frobenius, 0.0);

  s = paper.evaluate({});
  EXPECT_TRUE(s.members.empty());
  EXPECT_TRUE(s.diagonal.empty());
  EXPECT_EQ(s.frobenius, 0.0);
  EXPECT_EQ(s.score, 0.0);
  EXPECT_EQ(paper.score({}), 0.0);
}

// Two classes sharing cell 0 and side 0, with side 0 on the boundary (weak): intersecting, so
// m = I = 1 in both profiles although p > 0 (1/2 paper, 2/3 released code); with side 0 strong
// the pair is hybrid and m = (p + 1) I.
TEST(ComplexityMatrix, IntersectingPairWithWeakSharedSideIgnoresP) {
  Example e;
  e.class_cells = csr({{0}, {0, 1}});
  e.class_sides = csr({{0}, {0}});
  e.side_cells = csr({{0, 1}});
  e.cell_neighbours = csr({{1}, {0}});
  e.i2 = {0, 0};
  e.i3 = {0, 0};
  e.weak = {1};
  e.relate();
  ASSERT_EQ(e.relations.list().size(), 1u);
  EXPECT_EQ(e.relations.list()[0].kind, RelationKind::kIntersecting);
  const SheetMatrix xu = e.matrix(MetricProfile::kXu2018Code);
  EXPECT_NEAR(xu.p(0), 2.0 / 3, kEps);
  EXPECT_NEAR(xu.value(0), 1.0, kEps);
  const SheetMatrix paper = e.matrix(MetricProfile::kPaper);
  EXPECT_NEAR(paper.p(0), 0.5, kEps);
  EXPECT_NEAR(paper.value(0), 1.0, kEps);

  e.weak.clear();
  e.relate();
  EXPECT_EQ(e.relations.list()[0].kind, RelationKind::kHybrid);
  EXPECT_NEAR(e.matrix(MetricProfile::kXu2018Code).value(0), 5.0 / 3, kEps);
  EXPECT_NEAR(e.matrix(MetricProfile::kPaper).value(0), 1.5, kEps);
}

// The same routine numbers chords by ChordId: a chord matrix takes chord ids only (neither raw
// integers nor sheet ids), and gives the entries and metrics the sheet matrix gives for the
// same lists.
static_assert(std::is_invocable_v<decltype(&ChordMatrix::entry), const ChordMatrix&, ChordId, ChordId>);
static_assert(!std::is_invocable_v<decltype(&ChordMatrix::entry), const ChordMatrix&, SheetId, SheetId>);
static_assert(!std::is_invocable_v<decltype(&ChordMatrix::entry), const ChordMatrix&, std::uint32_t, std::uint32_t>);
static_assert(!std::is_invocable_v<decltype(&SheetMatrix::i2), const SheetMatrix&, ChordId>);
static_assert(std::is_same_v<decltype(ChordMatrix::Metrics::members), std::vector<ChordId>>);
static_assert(std::is_same_v<decltype(ChordMatrix::Relations::Relation::a), ChordId>);

TEST(ComplexityMatrix, ChordMatrixIsIndexedByChordIds) {
  const ExampleOf<ChordIds> e = three_classes<ChordIds>();
  const ChordMatrix chords = e.matrix(MetricProfile::kPaper);
  const SheetMatrix sheet_matrix = three_classes().matrix(MetricProfile::kPaper);
  ASSERT_EQ(chords.size(), 3u);
  std::vector<ChordId> all;
  for (ChordId c : chords.classes()) all.push_back(c);
  EXPECT_EQ(all, (std::vector<ChordId>{ChordId(0), ChordId(1), ChordId(2)}));
  EXPECT_NEAR(chords.entry(ChordId(1), ChordId(0)), 1.2, kEps);
  EXPECT_NEAR(chords.entry(ChordId(2), ChordId(1)), 2.0, kEps);
  EXPECT_EQ(chords.i2(ChordId(1)), 1u);
  EXPECT_EQ(chords.i3(ChordId(2)), 1u);
  const auto& relation = chords.relations().list()[2];
  EXPECT_EQ(relation.a, ChordId(1));
  EXPECT_EQ(relation.b, ChordId(2));
  EXPECT_EQ(chords.relations().find(ChordId(2), ChordId(0)), 1u);
  const std::vector<ChordId> pair{ChordId(2), ChordId(0)};
  const SubsetMetrics<ChordIds> s = chords.evaluate(pair);
  EXPECT_EQ(s.members, (std::vector<ChordId>{ChordId(0), ChordId(2)}));
  const SubsetMetrics<SheetIds> t = sheet_matrix.evaluate(sheets({2, 0}));
  EXPECT_EQ(s.diagonal, t.diagonal);
  EXPECT_EQ(s.frobenius, t.frobenius);
  EXPECT_NEAR(chords.score(pair), std::sqrt(0.125) / 2, kEps);
}

}  // namespace
}  // namespace hexproof
