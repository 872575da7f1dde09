// class_relations on hand-made cell and side lists (the three kinds, I counted through cell
// neighbours, weak sides, the neighbour lists and find()) and on the sheets of an L-shaped mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <type_traits>
#include <utility>
#include <vector>

#include "generators/polycube.h"
#include "reference/mesh/ids.h"
#include "reference/relations/class_relations.h"
#include "reference/sheets/base_complex_sheets.h"
#include "support/analysis.h"

using namespace hexproof::detail;

using namespace hexproof::generators;

namespace hexproof {
namespace {

using Rows = std::initializer_list<std::initializer_list<std::uint32_t>>;

Csr<std::uint32_t> csr(Rows rows) {
  Csr<std::uint32_t> c;
  for (const auto& r : rows) {
    for (std::uint32_t x : r) c.push_row_item(x);
    c.close_row();
  }
  return c;
}
std::vector<std::uint32_t> row(const Csr<std::uint32_t>& c, std::size_t i) { return {c[i].begin(), c[i].end()}; }
template <class Id>
std::vector<std::uint32_t> raw_row(IdSpan<Id> ids) {
  return {ids.raw().begin(), ids.raw().end()};
}
std::vector<std::uint32_t> raw_row(std::span<const std::uint32_t> items) { return {items.begin(), items.end()}; }

// Cells 0..4, neighbours 0-1, 1-2 and 3-4; sides 0..4, sides 3 and 4 weak (on the boundary).
//   class 0: cells {0, 1, 2}  sides {0, 1}
//   class 1: cells {0, 2}     sides {1, 2}   with 0: cells 0 and 2 (not neighbours: I = 2), side 1
//   class 2: cells {3}        sides {0, 3}   with 0: side 0 only; with 3: weak side 3 only
//   class 3: cells {1, 4}     sides {3, 4}   with 0: cell 1 only
//   class 4: cells {4}        sides {4}      with 3: cell 4 and weak side 4
struct Sample {
  Csr<std::uint32_t> cells = csr({{0, 1, 2}, {0, 2}, {3}, {1, 4}, {4}});
  Csr<std::uint32_t> sides = csr({{0, 1}, {1, 2}, {0, 3}, {3, 4}, {4}});
  Csr<std::uint32_t> neighbours = csr({{1}, {0, 2}, {1}, {4}, {3}});
  std::vector<std::uint8_t> weak{0, 0, 0, 1, 1};
};

template <class ClassId>
void expect_relation(const ClassRelation<ClassId>& r, std::uint32_t a, std::uint32_t b, RelationKind kind,
                     std::uint32_t shared_cells, std::uint32_t groups, std::uint32_t shared_sides) {
  EXPECT_EQ(r.a.value, a);
  EXPECT_EQ(r.b.value, b);
  EXPECT_EQ(r.kind, kind) << a << "-" << b << " is " << relation_kind_name(r.kind);
  EXPECT_EQ(r.shared_cells, shared_cells) << a << "-" << b;
  EXPECT_EQ(r.groups, groups) << a << "-" << b;
  EXPECT_EQ(r.shared_sides, shared_sides) << a << "-" << b;
}

TEST(ClassRelations, KindNames) {
  EXPECT_STREQ(relation_kind_name(RelationKind::kAdjacent), "adjacent");
  EXPECT_STREQ(relation_kind_name(RelationKind::kIntersecting), "intersecting");
  EXPECT_STREQ(relation_kind_name(RelationKind::kHybrid), "hybrid");
}

TEST(ClassRelations, NoClasses) {
  const Csr<std::uint32_t> none;
  const SheetRelations r = SheetRelations::build(none, none, none);
  EXPECT_TRUE(r.list().empty());
  EXPECT_EQ(r.class_count(), 0u);
  EXPECT_EQ(r.find(SheetId(0), SheetId(1)), kNone);
}

TEST(ClassRelations, DisjointClassesAreUnrelated) {
  const SheetRelations r = SheetRelations::build(csr({{0}, {1}, {}}), csr({{0}, {1}, {2}}), csr({{1}, {0}}));
  EXPECT_TRUE(r.list().empty());
  ASSERT_EQ(r.class_count(), 3u);
  for (SheetId c : id_range<SheetId>(3)) EXPECT_TRUE(r.neighbours(c).empty());
  EXPECT_EQ(r.find(SheetId(0), SheetId(1)), kNone);
}

TEST(ClassRelations, KindsAndGroupsWithWeakSides) {
  const Sample s;
  const SheetRelations r = SheetRelations::build(s.cells, s.sides, s.neighbours, s.weak);
  ASSERT_EQ(r.list().size(), 4u);  // 2-3 share only a weak side: no relation
  expect_relation(r.list()[0], 0, 1, RelationKind::kHybrid, 2, 2, 1);
  expect_relation(r.list()[1], 0, 2, RelationKind::kAdjacent, 0, 0, 1);
  expect_relation(r.list()[2], 0, 3, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[3], 3, 4, RelationKind::kIntersecting, 1, 1, 1);  // weak side counted, not adjacent
  EXPECT_EQ(raw_row(r.shared_cell_ids(0)), (std::vector<std::uint32_t>{0, 2}));
  EXPECT_TRUE(r.shared_cell_ids(1).empty());
  EXPECT_EQ(raw_row(r.shared_cell_ids(2)), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(raw_row(r.shared_cell_ids(3)), (std::vector<std::uint32_t>{4}));
  EXPECT_EQ(raw_row(r.shared_side_ids(0)), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(raw_row(r.shared_side_ids(1)), (std::vector<std::uint32_t>{0}));
  EXPECT_TRUE(r.shared_side_ids(2).empty());
  EXPECT_EQ(raw_row(r.shared_side_ids(3)), (std::vector<std::uint32_t>{4}));
}

TEST(ClassRelations, WithoutWeakSidesEverySharedSideMakesAdjacency) {
  const Sample s;
  const SheetRelations r = SheetRelations::build(s.cells, s.sides, s.neighbours);
  ASSERT_EQ(r.list().size(), 5u);
  expect_relation(r.list()[0], 0, 1, RelationKind::kHybrid, 2, 2, 1);
  expect_relation(r.list()[1], 0, 2, RelationKind::kAdjacent, 0, 0, 1);
  expect_relation(r.list()[2], 0, 3, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[3], 2, 3, RelationKind::kAdjacent, 0, 0, 1);
  expect_relation(r.list()[4], 3, 4, RelationKind::kHybrid, 1, 1, 1);
}

TEST(ClassRelations, NeighbourListsAndFind) {
  const Sample s;
  const SheetRelations r = SheetRelations::build(s.cells, s.sides, s.neighbours, s.weak);
  ASSERT_EQ(r.class_count(), 5u);
  EXPECT_EQ(raw_row(r.neighbours(SheetId(0))), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(raw_row(r.neighbours(SheetId(1))), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(raw_row(r.neighbours(SheetId(2))), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(raw_row(r.neighbours(SheetId(3))), (std::vector<std::uint32_t>{0, 4}));
  EXPECT_EQ(raw_row(r.neighbours(SheetId(4))), (std::vector<std::uint32_t>{3}));
  EXPECT_EQ(raw_row(r.neighbour_relations(SheetId(0))), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(raw_row(r.neighbour_relations(SheetId(1))), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(raw_row(r.neighbour_relations(SheetId(2))), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(raw_row(r.neighbour_relations(SheetId(3))), (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(raw_row(r.neighbour_relations(SheetId(4))), (std::vector<std::uint32_t>{3}));
  EXPECT_EQ(r.find(SheetId(0), SheetId(3)), 2u);
  EXPECT_EQ(r.find(SheetId(3), SheetId(0)), 2u);  // either order
  EXPECT_EQ(r.find(SheetId(4), SheetId(3)), 3u);
  EXPECT_EQ(r.find(SheetId(2), SheetId(3)), kNone);  // weak side only
  EXPECT_EQ(r.find(SheetId(1), SheetId(2)), kNone);
  EXPECT_EQ(r.find(SheetId(2), SheetId(2)), kNone);
  EXPECT_EQ(r.find(SheetId(9), SheetId(0)), kNone);  // out of range
}

TEST(ClassRelations, GroupsJoinSharedCellsThroughNeighbours) {
  // Both classes pass through cells 0..4 (neighbours 0-1, 1-2, 3-4): two groups, {0, 1, 2} and
  // {3, 4}. Joining 2-3 makes one group.
  const auto cells = csr({{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}});
  const auto sides = csr({{}, {}});
  SheetRelations r = SheetRelations::build(cells, sides, csr({{1}, {0, 2}, {1}, {4}, {3}}));
  ASSERT_EQ(r.list().size(), 1u);
  expect_relation(r.list()[0], 0, 1, RelationKind::kIntersecting, 5, 2, 0);
  r = SheetRelations::build(cells, sides, csr({{1}, {0, 2}, {1, 3}, {2, 4}, {3}}));
  ASSERT_EQ(r.list().size(), 1u);
  expect_relation(r.list()[0], 0, 1, RelationKind::kIntersecting, 5, 1, 0);
  // Neighbours only through a cell one class lacks do not join: 0 and 2 via 1.
  r = SheetRelations::build(csr({{0, 1, 2}, {0, 2}}), sides, csr({{1}, {0, 2}, {1}}));
  ASSERT_EQ(r.list().size(), 1u);
  EXPECT_EQ(r.list()[0].groups, 2u);
}

TEST(ClassRelations, ThreeClassesSharingOneCellArePairwiseRelated) {
  const SheetRelations r =
      SheetRelations::build(csr({{7}, {7}, {7}}), csr({{}, {}, {}}), Csr<std::uint32_t>::build(8, [](auto) {}));
  ASSERT_EQ(r.list().size(), 3u);
  expect_relation(r.list()[0], 0, 1, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[1], 0, 2, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[2], 1, 2, RelationKind::kIntersecting, 1, 1, 0);
}

// For chords the same lists give the same relations, numbered by ChordId, their cells
// QuadComponentIds and their sides QuadLinkIds (the sides of a 2D complex are its links).
static_assert(std::is_same_v<decltype(ChordRelations::Relation::a), ChordId>);
static_assert(std::is_same_v<decltype(std::declval<ChordRelations>().shared_side_ids(0)[0]), QuadLinkId>);
static_assert(std::is_same_v<decltype(std::declval<ChordRelations>().shared_cell_ids(0)[0]), QuadComponentId>);
static_assert(!std::is_invocable_v<decltype(&ChordRelations::find), const ChordRelations&, SheetId, SheetId>);
static_assert(!std::is_invocable_v<decltype(&ChordRelations::neighbours), const ChordRelations&, std::uint32_t>);

TEST(ClassRelations, ChordsAreNumberedByChordIds) {
  const Sample s;
  const ChordRelations c = ChordRelations::build(s.cells, s.sides, s.neighbours, s.weak);
  ASSERT_EQ(c.list().size(), 4u);
  expect_relation(c.list()[3], 3, 4, RelationKind::kIntersecting, 1, 1, 1);
  EXPECT_EQ(c.find(ChordId(4), ChordId(3)), 3u);
  EXPECT_EQ(c.shared_side_ids(3)[0], QuadLinkId(4));
  EXPECT_EQ(c.shared_cell_ids(0)[1], QuadComponentId(2));
  std::vector<ChordId> around;
  for (ChordId n : c.neighbours(ChordId(0))) around.push_back(n);
  EXPECT_EQ(around, (std::vector<ChordId>{ChordId(1), ChordId(2), ChordId(3)}));
}

// The L of three unit blocks A = 0, B = 1 (beside A along x) and C = 2 (beside A along y),
// worked by hand as in docs/definitions.md: sheets Z {A, B, C}, X1 {A, C}, X2 {B}, Y1 {A, B},
// Y2 {C}; paper side patches are the block faces perpendicular to the sheet's links:
//   0-5 bottoms and tops of A, B, C; 6 A x=0, 7 A|B, 8 C x=0, 9 C x=1, 10 B x=2;
//   11 A y=0, 12 A|C, 13 B y=0, 14 B y=1, 15 C y=2.
TEST(ClassRelations, LShapeOfThreeBlocks) {
  const auto sheets = csr({{0, 1, 2}, {0, 2}, {1}, {0, 1}, {2}});
  const auto sides = csr({{0, 1, 2, 3, 4, 5}, {6, 7, 8, 9}, {7, 10}, {11, 12, 13, 14}, {12, 15}});
  const auto blocks = csr({{1, 2}, {0}, {0}});
  const SheetRelations r = SheetRelations::build(sheets, sides, blocks);
  ASSERT_EQ(r.list().size(), 9u);
  expect_relation(r.list()[0], 0, 1, RelationKind::kIntersecting, 2, 1, 0);  // A and C touch: one group
  expect_relation(r.list()[1], 0, 2, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[2], 0, 3, RelationKind::kIntersecting, 2, 1, 0);
  expect_relation(r.list()[3], 0, 4, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[4], 1, 2, RelationKind::kAdjacent, 0, 0, 1);  // the A|B face
  expect_relation(r.list()[5], 1, 3, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[6], 1, 4, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[7], 2, 3, RelationKind::kIntersecting, 1, 1, 0);
  expect_relation(r.list()[8], 3, 4, RelationKind::kAdjacent, 0, 0, 1);  // the A|C face
  EXPECT_EQ(r.find(SheetId(2), SheetId(4)), kNone);                                      // B and C: nothing in common
  EXPECT_EQ(raw_row(r.shared_side_ids(4)), (std::vector<std::uint32_t>{7}));
  EXPECT_EQ(raw_row(r.shared_side_ids(8)), (std::vector<std::uint32_t>{12}));
}

// The same L as a mesh (three 2 x 2 x 2 blocks): class_relations on its real sheets, paper side
// patches and component neighbours gives the relations worked out above, found by each sheet's
// blocks rather than by ids (ids follow the smallest link).
TEST(ClassRelations, LShapeMesh) {
  const testing::Analysis b = testing::analyse(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2));
  const CellComplexView view = b.bc.cell_view();
  ASSERT_EQ(view.cell_count, 3u);
  const BaseComplexSheets sheets = BaseComplexSheets::build(view);
  ASSERT_EQ(sheets.sheet_count(), 5u);
  Csr<std::uint32_t> cells, sides;
  for (SheetId s : sheets.sheet_ids()) {
    for (std::uint32_t c : sheets.components(s).raw()) cells.push_row_item(c);
    cells.close_row();
    for (std::uint32_t p : sheets.side_patches(s).raw()) sides.push_row_item(p);
    sides.close_row();
  }
  const auto neighbours = Csr<std::uint32_t>::build(3, [&](auto emit) {
    for (const auto& sc : view.side_cells) {
      if (sc[1] == CellComplexView::kOutside || sc[0] == sc[1]) continue;
      emit(sc[0], sc[1]);
      emit(sc[1], sc[0]);
    }
  });
  // A is the block with two neighbours; B and C the others.
  std::uint32_t a = 0;
  while (neighbours[a].size() != 2) ++a;
  const std::uint32_t bb = neighbours[a][0], cc = neighbours[a][1];
  auto sheet_with = [&](std::vector<std::uint32_t> blocks) {
    std::sort(blocks.begin(), blocks.end());
    for (std::uint32_t s = 0; s < 5; ++s) {
      if (row(cells, s) == blocks) return s;
    }
    ADD_FAILURE() << "no sheet of exactly those blocks";
    return 0u;
  };
  const std::uint32_t z = sheet_with({a, bb, cc}), x1 = sheet_with({a, cc}), x2 = sheet_with({bb});
  const std::uint32_t y1 = sheet_with({a, bb}), y2 = sheet_with({cc});
  const SheetRelations r = SheetRelations::build(cells, sides, neighbours);
  ASSERT_EQ(r.list().size(), 9u);
  auto relation = [&](std::uint32_t s, std::uint32_t t) -> const SheetRelations::Relation& {
    const std::uint32_t i = r.find(SheetId(s), SheetId(t));
    EXPECT_NE(i, kNone) << s << "-" << t;
    return r.list()[i == kNone ? 0 : i];
  };
  auto lo = [](std::uint32_t s, std::uint32_t t) { return std::min(s, t); };
  auto hi = [](std::uint32_t s, std::uint32_t t) { return std::max(s, t); };
  for (const auto& [s, t, shared] : std::vector<std::array<std::uint32_t, 3>>{
           {z, x1, 2}, {z, x2, 1}, {z, y1, 2}, {z, y2, 1}, {x1, y1, 1}, {x1, y2, 1}, {x2, y1, 1}}) {
    expect_relation(relation(s, t), lo(s, t), hi(s, t), RelationKind::kIntersecting, shared, 1, 0);
  }
  expect_relation(relation(x1, x2), lo(x1, x2), hi(x1, x2), RelationKind::kAdjacent, 0, 0, 1);
  expect_relation(relation(y1, y2), lo(y1, y2), hi(y1, y2), RelationKind::kAdjacent, 0, 0, 1);
  EXPECT_EQ(r.find(SheetId(x2), SheetId(y2)), kNone);
  // The side shared by X1 and X2 is the A|B face, the one by Y1 and Y2 the A|C face.
  const auto shared_side = [&](std::uint32_t s, std::uint32_t t) {
    return r.shared_side_ids(r.find(SheetId(s), SheetId(t)))[0].value;
  };
  EXPECT_EQ(view.side_cells[shared_side(x1, x2)], (std::array<std::uint32_t, 2>{lo(a, bb), hi(a, bb)}));
  EXPECT_EQ(view.side_cells[shared_side(y1, y2)], (std::array<std::uint32_t, 2>{lo(a, cc), hi(a, cc)}));
}

}  // namespace
}  // namespace hexproof
