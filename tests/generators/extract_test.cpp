#include "generators/extract.h"

#include <gtest/gtest.h>

#include "generators/dice.h"
#include "generators/grid.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/revolve.h"
#include "reference/dual/fine_dual.h"
#include "reference/sheets/sheet_decomposition.h"
#include "support/analysis.h"
#include "support/test_meshes.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Extracting a sheet of a 3 x 2 x 2 grid removes one layer: a 2 x 2 x 2 grid's counts.
TEST(Extract, RemovesOneLayerOfAGrid) {
  const HexMesh m = extract_sheet(make_grid(3, 2, 2), 0, 1);  // the x-layer i = 0
  EXPECT_EQ(m.hex_count(), 8u);
  EXPECT_EQ(m.vertex_count(), 27u);
  const Topology t = Topology::build(m);
  EXPECT_TRUE(validate(m, t).valid());
}

// Extract undoes dice: dicing a sheet twice and collapsing one copy gives back the counts and
// the base complex.
TEST(Extract, UndoesDice) {
  const HexMesh base = make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2);
  const std::uint32_t s = sheet_of_edge(base, 0, 1);
  const Topology topo = Topology::build(base);
  std::vector<std::uint8_t> flags(FineDual::build(topo).sheet_count(), 0);
  flags[s] = 1;
  const HexMesh diced = dice(base, 2, flags);
  ASSERT_GT(diced.hex_count(), base.hex_count());
  // Edge 0-1 (edge id 0) was split first: its midpoint is the first new vertex. Collapsing the
  // copy between vertex 0 and that midpoint removes one of the two parallel sheets.
  const HexMesh back = extract_sheet(diced, 0, static_cast<std::uint32_t>(base.vertex_count()));
  EXPECT_EQ(back.hex_count(), base.hex_count());
  EXPECT_EQ(back.vertex_count(), base.vertex_count());
  const testing::Analysis a = testing::analyse(base), b = testing::analyse(back);
  EXPECT_EQ(a.bc.component_count(), b.bc.component_count());
  EXPECT_EQ(a.bc.corner_count(), b.bc.corner_count());
  EXPECT_EQ(a.sing.curve_count(), b.sing.curve_count());
  EXPECT_TRUE(validate(back, b.topo).valid());
}

// Extract undoes pillowing: collapsing the padding layer gives back the box's counts.
TEST(Extract, UndoesPadding) {
  const HexMesh box = make_grid(2, 2, 2);
  const HexMesh padded = pad(box);
  // A vertex of the old boundary (kept on the outside) and its inner copy: a padding edge.
  const std::uint32_t outer = 0, inner = static_cast<std::uint32_t>(box.vertex_count());
  const HexMesh back = extract_sheet(padded, outer, inner);
  EXPECT_EQ(back.hex_count(), box.hex_count());
  EXPECT_EQ(back.vertex_count(), box.vertex_count());
  EXPECT_EQ(testing::analyse(back).bc.component_count(), 1u);
}

// Refusals: the only layer of a grid (nothing would be left); one block of a ring of three
// (the two others would end up on the same eight vertices); a self-intersecting sheet; a pair
// of vertices that is not an edge.
TEST(Extract, RefusesDegeneratingCollapses) {
  EXPECT_THROW(extract_sheet(make_grid(1, 2, 2), 0, 1), ExtractionRefused);
  EXPECT_THROW(extract_sheet(testing::hex_ring(3), 0, 4), ExtractionRefused);
  EXPECT_THROW(extract_sheet(revolve_square(1, 8, 1), 0, 1), ExtractionRefused);
  EXPECT_THROW(extract_sheet(make_grid(1, 1, 1), 0, 6), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
