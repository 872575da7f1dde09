// The main-sheet walk of docs/definitions.md ("Main sheets") worked by hand on the plus of five
// hexes, where the tie-breaks decide the main set.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "generators/polycube.h"
#include "properties/cover_rederived.h"
#include "reference/main_sheets/cover_search.h"
#include "reference/sheets/sheet_decomposition.h"
#include "support/analysis.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using Ids = std::vector<std::uint32_t>;

std::vector<Ids> raw_sets(const std::vector<std::vector<SheetId>>& sets) {
  std::vector<Ids> out;
  out.reserve(sets.size());
  for (const auto& s : sets) out.push_back(raw_ids(s));
  return out;
}

// Voxels C = (1,1), W = (0,1), E = (2,1), S = (1,0), N = (1,2), one hex each: every hex is its
// own component, numbered as the voxels, C 0, W 1, E 2, S 3, N 4. Sheets (numbered by smallest
// member): 0 the x-links through the column S-C-N {0,3,4}, 1 the y-links of S alone {3}, 2 the
// z-links through all five, 3 the x-links of W {1}, 4 the y-links through the row W-C-E
// {0,1,2}, 5 the x-links of E {2}, 6 the y-links of N {4}.
// Relations: sheet 2 meets every other (sharing 3 with sheets 0 and 4, 1 with the arms); 0 meets
// 1, 4 and 6 in one hex each, 4 meets 3 and 5 likewise; 0 is adjacent to 3 and 5 (0 shared
// hexes, p = 1 / (6 + 2)), 4 to 1 and 6.
//
// Walks (next = untaken neighbour sharing the fewest hexes, ties to the larger sheet, then the
// lower id; breadth first takes all the tied ones in that order):
//   start 0, depth first: 3 (shares 0; 3 and 5 tie, lower id), then from 3 the sheets sharing
//     1 are 2 (5 hexes) and 4 (3 hexes): the larger, 2, covers all. {0, 2, 3} loses 3 then 0 to
//     redundancy: {2}.
//   start 0, breadth first: 3 and 5 (both share 0): {0, 3, 5}.
//   start 1: 4, then 6 (shares 0): {1, 4, 6}, both walks.
//   start 2 covers all: {2}. Starts 3 and 5 give {0, 3, 5}; 6 gives {1, 4, 6}; 4 depth first
//     goes 1, then 2 (larger than 0): {2}.
// Scores: {0, 3, 5} and {1, 4, 6} hold two adjacent pairs of m = 1/8 each: sqrt(4 / 64) / 3 =
// 1/12; {2} scores 0. The two tie on score and size; the smaller id list, {0, 3, 5}, wins:
// three main sheets. Breaking the size tie towards the smaller sheet instead sends the depth-first
// walk from 3 to 4, giving the intersecting pair {0, 4} (score sqrt(2) / 2): two main sheets.
TEST(MainSheetWalk, PlusOfFiveHexesWorkedByHand) {
  const testing::Analysis a = testing::analyse(make_polycube({{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 0}}, 1));
  ASSERT_EQ(a.bc.component_count(), 5u);
  for (ComponentId c : a.bc.components()) ASSERT_EQ(a.bc.component_hexes(c)[0].value, c.value);
  const SheetDecomposition d(a.bc, MetricProfile::kPaper);
  const std::vector<Ids> sheets = {{0, 3, 4}, {3}, {0, 1, 2, 3, 4}, {1}, {0, 1, 2}, {2}, {4}};
  ASSERT_EQ(d.sheets().sheet_count(), sheets.size());
  for (std::uint32_t s = 0; s < sheets.size(); ++s) {
    const auto c = d.sheet_components()[s];
    EXPECT_EQ(Ids(c.begin(), c.end()), sheets[s]) << "sheet " << s;
  }
  for (const auto& [x, y] : {std::pair{0u, 3u}, {0u, 5u}, {1u, 4u}, {4u, 6u}}) {
    const std::uint32_t r = d.relations().find(SheetId(x), SheetId(y));
    ASSERT_NE(r, kNone);
    EXPECT_EQ(d.relations().list()[r].kind, RelationKind::kAdjacent);
    EXPECT_DOUBLE_EQ(d.matrix().value(r), 1.0 / 8);
  }

  const CoverSearchInput<SheetIds> search{d.sheet_components(), a.bc.component_count(), d.relations()};
  const std::vector<Ids> discovered = {{2}, {0, 3, 5}, {1, 4, 6}};
  EXPECT_EQ(raw_sets(candidate_covers(search)), discovered);
  EXPECT_EQ(raw_sets(properties::rederived_candidate_covers(d)), discovered);

  const auto& m = d.main();
  EXPECT_EQ(raw_ids(m.main), (Ids{0, 3, 5}));
  EXPECT_EQ(m.candidate_count, 3u);
  ASSERT_EQ(m.top.size(), 3u);
  EXPECT_EQ(raw_ids(m.top[1].members), (Ids{1, 4, 6}));
  EXPECT_EQ(raw_ids(m.top[2].members), (Ids{2}));
  EXPECT_DOUBLE_EQ(m.top[0].score, 1.0 / 12);
  EXPECT_DOUBLE_EQ(m.top[1].score, 1.0 / 12);
  EXPECT_EQ(m.top[2].score, 0.0);
  // The pair the reversed tie-break would choose scores higher but is no candidate of the rule.
  EXPECT_DOUBLE_EQ(d.matrix().score(std::vector<SheetId>{SheetId(0), SheetId(4)}), std::sqrt(2.0) / 2);
  EXPECT_EQ(properties::main_sheets_rederived(d), "");
}

// The released code's profile removes redundancy largest sheet first and ranks the set of all
// sheets too; the re-derivation follows it on the same plus.
TEST(MainSheetWalk, PlusOfFiveHexesInTheXu2018Profile) {
  const testing::Analysis a = testing::analyse(make_polycube({{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 0}}, 1));
  const SheetDecomposition d(a.bc, MetricProfile::kXu2018Code);
  EXPECT_EQ(properties::main_sheets_rederived(d), "");
  // The three walk covers and the set of all seven, which scores highest.
  EXPECT_EQ(d.main().candidate_count, 4u);
  EXPECT_EQ(raw_ids(d.main().main), (Ids{0, 1, 2, 3, 4, 5, 6}));
}

}  // namespace
}  // namespace hexproof
