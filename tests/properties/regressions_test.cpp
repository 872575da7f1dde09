// Shrunk counterexamples met while the property suite was written, kept as plain tests. Each
// names the recipe RapidCheck printed and what was wrong (in the property or in the code).
#include <gtest/gtest.h>

#include "properties/catalogue.h"
#include "properties/mesh_recipe.h"
#include "properties/metric_properties.h"
#include "properties/operation_laws.h"

namespace hexproof {
namespace {

using properties::BaseKind;
using properties::MeshRecipe;

void expect_all_hold(const MeshRecipe& r, std::uint64_t law_seed, MetricProfile profile = MetricProfile::kPaper) {
  SCOPED_TRACE(properties::describe(r));
  const HexMesh m = properties::build_mesh(r);
  const auto a = properties::analyse_mesh(m, profile);
  for (const auto& p : properties::check_mesh_properties(*a)) EXPECT_EQ(p.violation, "") << p.name;
  for (const auto& p : properties::check_operation_laws(m, law_seed)) EXPECT_EQ(p.violation, "") << p.name;
}

MeshRecipe revolve(std::uint32_t m, std::uint32_t steps, std::uint32_t turns) {
  MeshRecipe r;
  r.base = BaseKind::kRevolve;
  r.size[0] = m;
  r.size[1] = steps;
  r.size[2] = turns;
  return r;
}

TEST(PropertyRegressions, SingleHex) { expect_all_hold(MeshRecipe{}, 0); }

// "revolve m 1 steps 3 quarter-turns 0", xu2018-code profile: a ring of three hexes has no
// relation between sheets, so every entry of M (the diagonal is a row sum there) is 0 and
// effectiveness is 0 by convention. The property first claimed effectiveness > 0 in both
// profiles; in xu2018-code it is in [0, 1] and 0 exactly when the main matrix is 0.
TEST(PropertyRegressions, RingOfThreeHexesHasZeroEffectivenessInXu2018Profile) {
  const auto a = properties::analyse_mesh(properties::build_mesh(revolve(1, 3, 0)), MetricProfile::kXu2018Code);
  EXPECT_EQ(a->sheets->main().effectiveness, 0.0);
  EXPECT_EQ(properties::effectiveness_bounded(*a->sheets), "");
  expect_all_hold(revolve(1, 3, 0), 1, MetricProfile::kXu2018Code);
}

// "revolve m 1 steps 3 quarter-turns 0", padding law: pad() moves each inner copy a quarter of
// the way to the centroid of its hexes, which on this coarse ring (120 degrees per hex) inverts
// hexes. The geometry is the generator's choice, not part of the law: the padding law is
// combinatorial (sheets, hexes, boundary valences, combinatorial validity) and holds.
TEST(PropertyRegressions, PaddingACoarseRingHoldsCombinatorially) {
  const HexMesh ring = properties::build_mesh(revolve(1, 3, 0));
  EXPECT_EQ(properties::padding_moves_boundary_singularities_inside(ring), "");
  EXPECT_EQ(properties::extract_undoes_padding(ring), "");
  expect_all_hold(revolve(1, 3, 0), 0);
}

// "tetsplit torus level 0 no quality", relabelling law, and corpus/2024_Tong_HybridOctreeHex/
// glass2.vtk (64 main sheets, 61 after relabel with seed 7's draw): the main sheets come from
// walks with id-based tie-breaks, and ids are numbered by smallest member, so renaming vertices
// can change the main set and with it ||M_main||_F and effectiveness. The relabelling law now
// compares everything except the main-sheet fields (FingerprintScope::kUpToLabels).
TEST(PropertyRegressions, MainSheetsMayDependOnLabelsEverythingElseMayNot) {
  MeshRecipe torus;
  torus.base = BaseKind::kTetsplit;
  torus.shape = properties::TetShape::kTorus;
  const HexMesh m = properties::build_mesh(torus);
  for (std::uint64_t seed = 0; seed < 8; ++seed) EXPECT_EQ(properties::invariant_under_relabel(m, seed), "") << seed;
}

// "revolve m 1 steps 4 quarter-turns 2 | dice sheet(seed 0) x2 | pillow all", extract-after-dice
// law (found by RapidCheck with a random seed): sheet 0 is one-sided; diced in two it stays one
// sheet running round twice, so the copy through the new midpoint also holds the other half of
// the old edge and its extraction is refused ("two edges of the sheet meet"). The law now
// applies to orientable sheets only; for those, dicing makes two sheets and extracting one
// gives the mesh back.
TEST(PropertyRegressions, ExtractAfterDiceSkipsOneSidedSheets) {
  MeshRecipe r = revolve(1, 4, 2);
  r.ops.push_back({properties::OpKind::kDice, 0, 2});
  r.ops.push_back({properties::OpKind::kPillowAll, 0, 0});
  const HexMesh m = properties::build_mesh(r);
  const auto a = properties::analyse_mesh(m);
  ASSERT_FALSE(a->dual.sheet(0).orientable);
  std::size_t orientable = 0;
  for (std::uint32_t s = 0; s < a->dual.sheet_count(); ++s) {
    EXPECT_EQ(properties::extract_undoes_dice(m, s), "") << "sheet " << s;
    orientable += a->dual.sheet(s).orientable;
  }
  EXPECT_GT(orientable, 0u);  // the law still runs on this mesh
}

}  // namespace
}  // namespace hexproof
