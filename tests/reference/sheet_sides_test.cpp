// Side patches of base-complex sheets in cube components (docs/definitions.md, "Side patch"),
// worked by hand on the box and the L of three cubes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "generators/grid.h"
#include "generators/polycube.h"
#include "properties/sheet_side_properties.h"
#include "reference/sheets/sheet_decomposition.h"
#include "support/analysis.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Box: one cube, 6 patches (its faces); each of the 3 sheets has as sides the 2 faces across
// its links, and the three pairs are disjoint: together the 6 faces, each once. The three
// sheets only cross (no shared side): p = 0, m = I = 1.
TEST(SheetSides, BoxSheetsTakeOppositeFaces) {
  const testing::Analysis a = testing::analyse(make_grid(2, 3, 4));
  const SheetDecomposition d(a.bc, MetricProfile::kPaper);
  ASSERT_EQ(a.bc.patch_count(), 6u);
  std::multiset<std::uint32_t> all;
  for (std::uint32_t s = 0; s < 3; ++s) {
    const auto sides = d.side_patches(SheetId(s)).raw();
    ASSERT_EQ(sides.size(), 2u);
    all.insert(sides.begin(), sides.end());
    // Opposite faces share no link.
    const auto l0 = a.bc.patch_links(PatchId(sides[0])), l1 = a.bc.patch_links(PatchId(sides[1]));
    for (LinkId l : l0) EXPECT_EQ(std::count(l1.begin(), l1.end(), l), 0);
  }
  EXPECT_EQ(all, (std::multiset<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  for (std::uint32_t r = 0; r < 3; ++r) {
    EXPECT_EQ(d.relations().list()[r].shared_sides, 0u);
    EXPECT_EQ(d.matrix().p(r), 0.0);
  }
  EXPECT_EQ(properties::side_patches_recounted(a.bc, d), "");
  EXPECT_EQ(properties::cube_sheet_sides_are_parallel_pairs(a.bc, d), "");
}

// L of cubes A (corner), B (+x), C (+y), each with 6 patches, AB and AC shared (16 patches).
// The z-sheet {A, B, C} has as sides the 3 bottom and 3 top patches; the x-sheet {A, C} has the
// two x-faces of A and of C, one of them AB; {B} has the two x-faces of B, one of them AB. So
// the two x-sheets share exactly AB (adjacent, p = 1 / (4 + 2)), and every pair crossing in a
// cube shares nothing there.
TEST(SheetSides, LShapeSidesInEachCube) {
  const testing::Analysis a = testing::analyse(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 1));
  const SheetDecomposition d(a.bc, MetricProfile::kPaper);
  ASSERT_EQ(a.bc.patch_count(), 16u);
  std::multiset<std::size_t> side_counts;
  for (std::uint32_t s = 0; s < d.sheets().sheet_count(); ++s) side_counts.insert(d.side_patches(SheetId(s)).size());
  EXPECT_EQ(side_counts, (std::multiset<std::size_t>{2, 2, 4, 4, 6}));
  std::size_t adjacent = 0;
  for (const auto& r : d.relations().list()) {
    if (r.shared_cells > 0) {
      EXPECT_EQ(r.shared_sides, 0u);
    } else {
      EXPECT_EQ(r.shared_sides, 1u);
      ++adjacent;
    }
  }
  EXPECT_EQ(adjacent, 2u);
  EXPECT_EQ(properties::side_patches_recounted(a.bc, d), "");
  EXPECT_EQ(properties::cube_sheet_sides_are_parallel_pairs(a.bc, d), "");
}

}  // namespace
}  // namespace hexproof
