#include "generators/dice.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/relabel.h"
#include "reference/base_complex/base_complex.h"
#include "reference/dual/fine_dual.h"
#include "reference/sheets/sheet_decomposition.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Dicing every sheet of an n^3 grid k times gives the (kn)^3 grid's counts.
TEST(Dice, AllSheetsOfAGridMultiplyByKCubed) {
  const HexMesh m = dice(make_grid(2, 3, 1), 3);
  EXPECT_EQ(m.hex_count(), 2u * 3 * 1 * 27);
  EXPECT_EQ(m.vertex_count(), 7u * 10 * 4);
  const Topology t = Topology::build(m);
  const ValidationReport r = validate(m, t);
  EXPECT_TRUE(r.valid());
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.999);
  EXPECT_EQ(FineDual::build(t).sheet_count(), 3u * (2 + 3 + 1));
}

// Dicing one sheet of a 2x2x2 grid twice splits its 4 hexes in two: 12 hexes, one more sheet.
TEST(Dice, OneSheetAddsOneParallelSheet) {
  const HexMesh g = make_grid(2, 2, 2);
  const std::uint32_t s = sheet_of_edge(g, 0, 1);  // the first x edge: the sheet of the layer i = 0
  const Topology topo = Topology::build(g);
  std::vector<std::uint8_t> flags(FineDual::build(topo).sheet_count(), 0);
  flags[s] = 1;
  const HexMesh m = dice(g, 2, flags);
  EXPECT_EQ(m.hex_count(), 12u);
  const Topology t = Topology::build(m);
  EXPECT_TRUE(validate(m, t).valid());
  EXPECT_EQ(FineDual::build(t).sheet_count(), 7u);
}

// The core invariant: dicing changes no base-complex count and no sheet metric.
TEST(Dice, KeepsTheBaseComplexAndTheMatrix) {
  for (const HexMesh& base : {pad(make_grid(2, 2, 2)), make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}}, 1),
                              relabel(make_polycube({{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 0}}, 1), 3)}) {
    const HexMesh diced = dice(base, 2);
    ASSERT_EQ(diced.hex_count(), base.hex_count() * 8);
    const Topology ta = Topology::build(base), tb = Topology::build(diced);
    const SingularityGraph sa = SingularityGraph::build(ta), sb = SingularityGraph::build(tb);
    const BaseComplex ba = BaseComplex::build(ta, sa), bb = BaseComplex::build(tb, sb);
    EXPECT_EQ(sa.curve_count(), sb.curve_count());
    EXPECT_EQ(ba.corner_count(), bb.corner_count());
    EXPECT_EQ(ba.link_count(), bb.link_count());
    EXPECT_EQ(ba.patch_count(), bb.patch_count());
    EXPECT_EQ(ba.component_count(), bb.component_count());
    const SheetDecomposition da(ba, MetricProfile::kPaper), db(bb, MetricProfile::kPaper);
    EXPECT_EQ(da.sheets().sheet_count(), db.sheets().sheet_count());
    EXPECT_NEAR(da.main().all_metrics.frobenius, db.main().all_metrics.frobenius, 1e-9);
    EXPECT_TRUE(validate(diced, tb).valid());
  }
}

TEST(Dice, RefusesBadArguments) {
  const HexMesh g = make_grid(1, 1, 1);
  EXPECT_THROW(dice(g, 0), std::invalid_argument);
  EXPECT_THROW(dice(g, 2, {1}), std::invalid_argument);
  EXPECT_THROW(sheet_of_edge(g, 0, 6), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
