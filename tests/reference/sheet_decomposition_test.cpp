#include "reference/sheets/sheet_decomposition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/grid.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/relabel.h"
#include "generators/revolve.h"
#include "support/analysis.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using Built = testing::Analysis;
Built build(HexMesh m) { return testing::analyse(std::move(m)); }

std::size_t count_kind(const SheetRelations& r, RelationKind k) {
  return static_cast<std::size_t>(
      std::count_if(r.list().begin(), r.list().end(), [&](const auto& x) { return x.kind == k; }));
}

// Box: three sheets (one per direction), each the single component; every pair shares it
// (I = 1) and no side patch (p = 0), so m_ij = 1. Diagonal c = mean(1, 1) + 0 + (0 + 1)^2 = 2,
// ||M||_F = sqrt(3 * 4 + 6 * 1) = sqrt(18). Every candidate is one sheet (score 0); the tie
// goes to the lowest id; its 1 x 1 matrix is c = 0 + 0 + 1.
TEST(SheetDecomposition, BoxGridWorkedByHand) {
  const Built b = build(make_grid(3, 3, 2));
  const SheetDecomposition d(b.bc, MetricProfile::kPaper);
  ASSERT_EQ(d.sheets().sheet_count(), 3u);
  for (std::uint32_t s = 0; s < 3; ++s) {
    EXPECT_EQ(d.sheets().components(SheetId(s)).size(), 1u);
    EXPECT_EQ(d.sheets().links(SheetId(s)).size(), 4u);
    EXPECT_EQ(d.side_patches(SheetId(s)).size(), 2u);
    EXPECT_TRUE(d.sheets().simple(SheetId(s)));
  }
  ASSERT_EQ(d.relations().list().size(), 3u);
  for (const auto& r : d.relations().list()) {
    EXPECT_EQ(r.kind, RelationKind::kIntersecting);
    EXPECT_EQ(r.groups, 1u);
    EXPECT_EQ(r.shared_sides, 0u);
  }
  EXPECT_DOUBLE_EQ(d.main().all_metrics.frobenius, std::sqrt(18.0));
  for (double c : d.main().all_metrics.diagonal) EXPECT_DOUBLE_EQ(c, 2.0);
  EXPECT_EQ(raw_ids(d.main().main), (std::vector<std::uint32_t>{0}));
  EXPECT_DOUBLE_EQ(d.main().main_metrics.frobenius, 1.0);
  EXPECT_DOUBLE_EQ(d.main().effectiveness, 1.0 / std::sqrt(18.0));
}

// Ring: the only links are the 4 closed loops, all in the ring direction: one sheet, whose
// patches all contain its links (no side patch). 1 x 1 matrix: c = 0 + 0 + 1.
TEST(SheetDecomposition, RingHasOneSheet) {
  const Built b = build(testing::hex_ring(6));
  const SheetDecomposition d(b.bc, MetricProfile::kPaper);
  ASSERT_EQ(d.sheets().sheet_count(), 1u);
  EXPECT_EQ(d.sheets().links(SheetId(0)).size(), 4u);
  EXPECT_EQ(d.side_patches(SheetId(0)).size(), 0u);
  EXPECT_TRUE(d.relations().list().empty());
  EXPECT_EQ(raw_ids(d.main().main), (std::vector<std::uint32_t>{0}));
  EXPECT_DOUBLE_EQ(d.main().all_metrics.frobenius, 1.0);
}

// L of cubes A (corner), B (+x), C (+y). z-links pass through all three: one z-sheet {A,B,C}.
// A and C share x-links (patch y = 1): x-sheets {A,C} and {B}; likewise y-sheets {A,B}, {C}.
// Relations: the z-sheet intersects the 4 others (I = 1, p = 0: m = 1); {A,C}x meets {A,B}y in
// A and {C}y in C, {B}x meets {A,B}y in B (m = 1); the two x-sheets share only the patch
// between A and B (adjacent, p = 1 / (4 + 2)), the two y-sheets likewise. The best-scoring
// cover is an adjacent pair: ||M - diag||_F / 2 = sqrt(2) / 6 / 2.
TEST(SheetDecomposition, LShapeWorkedByHand) {
  const Built b = build(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2));
  const SheetDecomposition d(b.bc, MetricProfile::kPaper);
  ASSERT_EQ(d.sheets().sheet_count(), 5u);
  std::vector<std::size_t> sizes;
  for (std::uint32_t s = 0; s < 5; ++s) sizes.push_back(d.sheets().components(SheetId(s)).size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 1, 2, 2, 3}));
  EXPECT_EQ(d.relations().list().size(), 9u);
  EXPECT_EQ(count_kind(d.relations(), RelationKind::kIntersecting), 7u);
  EXPECT_EQ(count_kind(d.relations(), RelationKind::kAdjacent), 2u);
  for (std::size_t r = 0; r < d.relations().list().size(); ++r) {
    if (d.relations().list()[r].kind == RelationKind::kAdjacent) {
      EXPECT_DOUBLE_EQ(d.matrix().value(r), 1.0 / 6.0);
    }
  }
  ASSERT_EQ(d.main().main.size(), 2u);
  EXPECT_DOUBLE_EQ(d.main().main_metrics.score, std::sqrt(2.0) / 6.0 / 2.0);
  const std::uint32_t rel = d.relations().find(d.main().main[0], d.main().main[1]);
  ASSERT_NE(rel, kNone);
  EXPECT_EQ(d.relations().list()[rel].kind, RelationKind::kAdjacent);
}

// Padded box: inner block + 6 slabs = 7 components; sheets x, y, z (inner block and the 4
// slabs around that axis) and the padding sheet (the 6 slabs through their thickness).
// |dS_x| = 2 inner faces + 2 diagonal patches on each of 4 slabs = 10; |dS_pad| = 6 inner + 6
// outer faces = 12. x and y share 3 components (one group) and the 4 diagonal patches between
// the x- and y-slabs: hybrid, m = (4/20 + 1) * 1 = 1.2. pad and x share the 4 slabs around x
// (one ring) and the inner block's 2 x-faces: m = (2/22 + 1) * 1 = 12/11.
TEST(SheetDecomposition, PaddedBoxWorkedByHand) {
  const Built b = build(pad(make_grid(2, 2, 2)));
  ASSERT_EQ(b.bc.component_count(), 7u);
  const SheetDecomposition d(b.bc, MetricProfile::kPaper);
  ASSERT_EQ(d.sheets().sheet_count(), 4u);
  std::uint32_t pad_sheet = 0;
  for (std::uint32_t s = 0; s < 4; ++s) {
    if (d.sheets().components(SheetId(s)).size() == 6) pad_sheet = s;
  }
  EXPECT_EQ(d.side_patches(SheetId(pad_sheet)).size(), 12u);
  ASSERT_EQ(d.relations().list().size(), 6u);
  for (std::size_t r = 0; r < 6; ++r) {
    const auto& x = d.relations().list()[r];
    EXPECT_EQ(x.kind, RelationKind::kHybrid);
    EXPECT_EQ(x.groups, 1u);
    const bool with_pad = x.a.value == pad_sheet || x.b.value == pad_sheet;
    EXPECT_DOUBLE_EQ(d.matrix().value(r), with_pad ? 12.0 / 11.0 : 1.2);
  }
  for (std::uint32_t s = 0; s < 4; ++s) {
    if (s != pad_sheet) {
      EXPECT_EQ(d.side_patches(SheetId(s)).size(), 10u);
    }
  }
  const double cx = (1.2 + 1.2 + 12.0 / 11.0) / 3 + 1, cpad = 12.0 / 11.0 + 1;
  const double fro2 = 6 * 1.44 + 6 * (12.0 / 11.0) * (12.0 / 11.0) + 3 * cx * cx + cpad * cpad;
  EXPECT_NEAR(d.main().all_metrics.frobenius, std::sqrt(fro2), 1e-12);
  // Best cover: two axis sheets (score sqrt(2 * 1.44) / 2) beat the padding sheet with one
  // axis sheet (sqrt(2) * 12/11 / 2).
  ASSERT_EQ(d.main().main.size(), 2u);
  EXPECT_TRUE(std::find(d.main().main.begin(), d.main().main.end(), SheetId(pad_sheet)) == d.main().main.end());
  EXPECT_NEAR(d.main().main_metrics.score, std::sqrt(2 * 1.44) / 2, 1e-12);
}

// The released code's profile on the box: side patches are the patches on the mesh boundary
// or facing a component outside the sheet, so each sheet has all 6 boundary patches. They
// are shared but on the boundary, so the relations stay intersecting and m = I = 1, although
// p (the components on either side of the shared side patches, the one block, over 1 + 1
// components) is 1/2. The diagonal is the row sum, 2. The set of all sheets is a candidate
// too, and with score sqrt(6) / 3 it beats every single sheet (score 0): the released code
// reports all three as main sheets.
TEST(SheetDecomposition, Xu2018ProfileOnBox) {
  const Built b = build(make_grid(2, 2, 2));
  const SheetDecomposition d(b.bc, MetricProfile::kXu2018Code);
  ASSERT_EQ(d.relations().list().size(), 3u);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(d.relations().list()[r].kind, RelationKind::kIntersecting);
    EXPECT_DOUBLE_EQ(d.matrix().p(r), 0.5);
    EXPECT_DOUBLE_EQ(d.matrix().value(r), 1.0);
  }
  for (std::uint32_t s = 0; s < 3; ++s) EXPECT_EQ(d.side_patches(SheetId(s)).size(), 6u);
  for (double c : d.main().all_metrics.diagonal) EXPECT_DOUBLE_EQ(c, 2.0);
  EXPECT_EQ(raw_ids(d.main().main), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(d.main().main_metrics.score, std::sqrt(6.0) / 3);
  EXPECT_DOUBLE_EQ(d.main().all_metrics.off_diagonal_frobenius, std::sqrt(6.0));
  EXPECT_DOUBLE_EQ(d.main().all_metrics.frobenius, std::sqrt(6.0 + 3 * 4.0));
}

// The L of LShapeWorkedByHand (blocks A corner, B +x, C +y; sheets Z = {A,B,C}, X1 = {A,C},
// X2 = {B}, Y1 = {A,B}, Y2 = {C}) in both profiles. Patches: A has 4 on the boundary, B and C
// 5 each, and AB, AC between blocks. Released-code side patches: Z the 14 boundary ones; X1
// those of A and C and AB; X2 those of B and AB; Y1 those of A and B and AC; Y2 those of C and AC.
// - The 7 pairs sharing a block (Z with each of the 4, X1-Y1, X1-Y2, X2-Y1) share only
//   boundary side patches (Z-X1: the 9 of A and C): intersecting, m = I = 1 in both profiles,
//   although the released code's p is positive (Z-X1: blocks A, C over 3 + 2 = 2/5; X1-Y1:
//   A over 2 + 2 = 1/4; X2-Y1: B over 1 + 2 = 1/3).
// - X1-X2 share AB only (not on the boundary): adjacent, m = p; paper p = 1 / (4 + 2) = 1/6,
//   released-code p = blocks A, B over 2 + 1 = 2/3. Y1-Y2 likewise through AC.
// Off-diagonal norms: paper sqrt(2 (7 + 2/36)), released code sqrt(2 (7 + 2 * 4/9)). Released-code
// diagonal (row sums): Z 4, X1 and Y1 1 + 1 + 1 + 2/3 = 11/3, X2 and Y2 1 + 1 + 2/3 = 8/3.
TEST(SheetDecomposition, LShapeBothProfilesIntersectingAcrossBoundarySides) {
  const Built b = build(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2));
  for (MetricProfile profile : {MetricProfile::kPaper, MetricProfile::kXu2018Code}) {
    const bool paper = profile == MetricProfile::kPaper;
    SCOPED_TRACE(profile_name(profile));
    const SheetDecomposition d(b.bc, profile);
    ASSERT_EQ(d.sheets().sheet_count(), 5u);
    ASSERT_EQ(d.relations().list().size(), 9u);
    std::size_t boundary_sharing = 0;
    for (std::uint32_t r = 0; r < 9; ++r) {
      const auto& x = d.relations().list()[r];
      const std::size_t na = d.sheets().components(x.a).size(), nb = d.sheets().components(x.b).size();
      if (x.shared_cells == 0) {
        EXPECT_EQ(x.kind, RelationKind::kAdjacent);
        EXPECT_EQ(na + nb, 3u);  // X1 with X2, Y1 with Y2
        EXPECT_DOUBLE_EQ(d.matrix().p(r), paper ? 1.0 / 6 : 2.0 / 3);
        EXPECT_DOUBLE_EQ(d.matrix().value(r), d.matrix().p(r));
        continue;
      }
      EXPECT_EQ(x.kind, RelationKind::kIntersecting);
      EXPECT_EQ(x.groups, 1u);
      EXPECT_DOUBLE_EQ(d.matrix().value(r), 1.0);
      if (paper) {
        EXPECT_EQ(x.shared_sides, 0u);
        EXPECT_DOUBLE_EQ(d.matrix().p(r), 0.0);
      } else {
        // Only boundary patches are shared, and p counts the shared blocks on their inner side.
        boundary_sharing += x.shared_sides > 0;
        EXPECT_DOUBLE_EQ(d.matrix().p(r), static_cast<double>(x.shared_cells) / static_cast<double>(na + nb));
        if (na == 3 || nb == 3) {
          EXPECT_EQ(x.shared_sides, na + nb == 5 ? 9u : 5u);  // Z-X1 (A, C), Z-X2 (B)
        }
      }
    }
    EXPECT_EQ(boundary_sharing, paper ? 0u : 7u);
    const auto& all = d.main().all_metrics;
    EXPECT_NEAR(all.off_diagonal_frobenius, std::sqrt(2 * (7 + (paper ? 2.0 / 36 : 8.0 / 9))), 1e-12);
    if (!paper) {
      std::vector<double> rows;
      for (std::uint32_t s = 0; s < 5; ++s) rows.push_back(all.diagonal[s]);
      std::sort(rows.begin(), rows.end());
      EXPECT_NEAR(rows[0], 8.0 / 3, 1e-12);
      EXPECT_NEAR(rows[1], 8.0 / 3, 1e-12);
      EXPECT_NEAR(rows[2], 11.0 / 3, 1e-12);
      EXPECT_NEAR(rows[3], 11.0 / 3, 1e-12);
      EXPECT_NEAR(rows[4], 4.0, 1e-12);
      EXPECT_NEAR(all.frobenius, std::sqrt(656.0 / 9), 1e-12);
    }
  }
}

// The released code's p counts boundary side patches too. Padded box (see PaddedBoxWorkedByHand:
// inner block, 6 slabs; axis sheets of 5 blocks, the padding sheet of the 6 slabs). Axis sheets
// x = {inner, slabs +-y, +-z} and y = {inner, slabs +-x, +-z} share the 4 patches between the
// x- and y-slabs (not on the boundary: hybrid) and the outer patches of the two z-slabs (on the
// boundary): p = the 4 x- and y-slabs and the 2 z-slabs over 5 + 5, 6/10, m = 1.6. An axis
// sheet and the padding sheet share the inner block's two faces across the axis (hybrid) and
// the outer patches of the 4 slabs around the axis: p = inner block, 2 + 4 slabs over 5 + 6,
// m = 18/11.
TEST(SheetDecomposition, Xu2018ProfileCountsBoundarySidesInP) {
  const Built b = build(pad(make_grid(2, 2, 2)));
  const SheetDecomposition d(b.bc, MetricProfile::kXu2018Code);
  ASSERT_EQ(d.sheets().sheet_count(), 4u);
  ASSERT_EQ(d.relations().list().size(), 6u);
  for (std::uint32_t r = 0; r < 6; ++r) {
    const auto& x = d.relations().list()[r];
    const bool with_pad = d.sheets().components(x.a).size() == 6 || d.sheets().components(x.b).size() == 6;
    EXPECT_EQ(x.kind, RelationKind::kHybrid);
    EXPECT_EQ(x.groups, 1u);
    EXPECT_EQ(x.shared_sides, 6u);
    EXPECT_DOUBLE_EQ(d.matrix().p(r), with_pad ? 7.0 / 11 : 0.6);
    EXPECT_DOUBLE_EQ(d.matrix().value(r), with_pad ? 18.0 / 11 : 1.6);
  }
}

// Relabelling changes no sheet statistic and no metric value.
TEST(SheetDecomposition, RelabellingKeepsMetrics) {
  const HexMesh m = make_polycube({{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 0}}, 1);
  const Built a = build(m);
  const SheetDecomposition da(a.bc, MetricProfile::kPaper);
  const Built b = build(relabel(m, 5));
  const SheetDecomposition db(b.bc, MetricProfile::kPaper);
  EXPECT_EQ(da.sheets().sheet_count(), db.sheets().sheet_count());
  EXPECT_NEAR(da.main().all_metrics.frobenius, db.main().all_metrics.frobenius, 1e-12);
  EXPECT_NEAR(da.main().main_metrics.frobenius, db.main().main_metrics.frobenius, 1e-12);
  EXPECT_EQ(da.main().main.size(), db.main().main.size());
}

}  // namespace
}  // namespace hexproof

namespace hexproof {
namespace {

// A self-intersecting base-complex sheet. A ring of 12 hexes whose square cross-section makes a
// quarter turn over the loop, with hex 0 pillowed: the pillow's singular edges cut the ring into
// 8 components (hex 0, its 6 pillow hexes, and the arc of the 11 other hexes). Along the arc
// the two cross-section directions are distinct, but the quarter turn joins them where the
// arc's two ends meet the pillow: one sheet comes back through the arc in its other
// cross-section direction, a 2-intersection (I2 > 0). Without the turn every sheet is simple.
TEST(SheetDecomposition, QuarterTurnRingWithPillowHasA2Intersection) {
  auto analyse = [](std::uint32_t quarter_turns) {
    const HexMesh ring = revolve_square(1, 12, quarter_turns);
    std::vector<std::uint8_t> shrink(ring.hex_count(), 0);
    shrink[0] = 1;
    return build(pillow(ring, shrink));
  };
  const Built twisted = analyse(1);
  ASSERT_EQ(twisted.bc.component_count(), 8u);
  const SheetDecomposition d(twisted.bc, MetricProfile::kPaper);
  std::uint32_t arc = 0;
  for (ComponentId c : twisted.bc.components()) {
    if (twisted.bc.component_hexes(c).size() == 11) arc = c.value;
  }
  std::size_t non_simple = 0;
  for (std::uint32_t s = 0; s < d.sheets().sheet_count(); ++s) {
    if (d.sheets().simple(SheetId(s))) continue;
    ++non_simple;
    std::uint32_t twice = 0, arc_multiplicity = 0;
    for (const SheetVisit& v : d.sheets().visits(SheetId(s))) {
      twice += v.multiplicity == 2;
      if (v.component.value == arc) arc_multiplicity = v.multiplicity;
    }
    EXPECT_EQ(d.sheets().i2(SheetId(s)), twice);
    EXPECT_GT(d.sheets().i2(SheetId(s)), 0u);
    EXPECT_EQ(arc_multiplicity, 2u);  // the arc is crossed in both cross-section directions
    // The diagonal entry counts the 2-intersections: c = mean + I2 + (I3 + 1)^2.
    const auto& all = d.main().all_metrics;
    const std::size_t row =
        static_cast<std::size_t>(std::find(all.members.begin(), all.members.end(), SheetId(s)) - all.members.begin());
    EXPECT_GE(all.diagonal[row], d.sheets().i2(SheetId(s)) + 1.0);
  }
  EXPECT_EQ(non_simple, 1u);
  EXPECT_EQ(d.sheets().i2(SheetId(0)), 4u);  // regression value, reviewed against the JSON report

  const Built plain = analyse(0);
  const SheetDecomposition dp(plain.bc, MetricProfile::kPaper);
  for (std::uint32_t s = 0; s < dp.sheets().sheet_count(); ++s) EXPECT_TRUE(dp.sheets().simple(SheetId(s)));
}

}  // namespace
}  // namespace hexproof
