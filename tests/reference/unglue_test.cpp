// unglue (reference/mesh/unglue.h) on generated meshes with a seam, with the counts of split
// vertices and of the result's components and sheets worked by hand in the comments.
#include <gtest/gtest.h>

#include "generators/grid.h"
#include "generators/polycube.h"
#include "generators/slit.h"
#include "reference/analysis/analysis.h"
#include "reference/mesh/seams.h"
#include "reference/mesh/unglue.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

std::vector<std::uint32_t> row(const UnglueReport& r, std::size_t i) {
  const auto c = r.copies[i];
  return {c.begin(), c.end()};
}

// The whole pipeline on the unglued mesh. Hex components are counted by boundary surfaces
// (every piece here is a ball, one sphere each).
Analysis analysed(HexMesh m) {
  Analysis a = analyze(std::move(m));
  EXPECT_TRUE(a.analysed()) << a.refusal();
  return a;
}

TEST(Unglue, ManifoldMeshIsUnchanged) {
  HexMesh g = make_grid(3, 2, 2);
  const HexMesh before = g;
  const UnglueReport r = unglue(g);
  EXPECT_TRUE(r.split.empty());
  EXPECT_EQ(r.new_vertices(), 0u);
  EXPECT_EQ(g, before);
}

TEST(Unglue, CubesSharingAnEdgeComeApart) {
  // Vertices 2 and 6 (the shared edge) each get one copy, numbered 14 and 15 after the 14 old
  // ones; cube 0 (the smaller hex) keeps the old ids, cube 1's corners 0 and 4 take the copies.
  HexMesh m = testing::cubes_sharing_edge();
  const UnglueReport r = unglue(m);
  EXPECT_EQ(r.split, (std::vector<std::uint32_t>{2, 6}));
  EXPECT_EQ(row(r, 0), (std::vector<std::uint32_t>{14}));
  EXPECT_EQ(row(r, 1), (std::vector<std::uint32_t>{15}));
  ASSERT_EQ(m.vertex_count(), 16u);
  EXPECT_EQ(m.hex(HexId(0))[2], 2u);
  EXPECT_EQ(m.hex(HexId(1))[0], 14u);
  EXPECT_EQ(m.hex(HexId(1))[4], 15u);
  EXPECT_EQ(m.point(VertexId(14)).x, m.point(VertexId(2)).x);
  EXPECT_EQ(m.point(VertexId(15)).z, m.point(VertexId(6)).z);
  EXPECT_TRUE(find_seams(m).empty());
  const Analysis a = analysed(std::move(m));
  EXPECT_TRUE(a.validation().valid());
  EXPECT_EQ(a.validation().euler_boundary, (std::vector<std::int64_t>{2, 2}));
}

TEST(Unglue, PolycubeBlocksGluedAlongAnEdge) {
  // Voxels (0,0,0) and (1,1,0) subdivided twice: 2 * 27 - 3 = 51 vertices, the 3 on the shared
  // line split once each -> 54 = two separate 2x2x2 grids: 2 hex components (two spheres as
  // boundary), 2 base-complex components (each block is one cube), 2 * 3 * 2 = 12 fine sheets.
  HexMesh m = make_polycube({{0, 0, 0}, {1, 1, 0}}, 2);
  ASSERT_EQ(m.vertex_count(), 51u);
  const UnglueReport r = unglue(m);
  EXPECT_EQ(r.split.size(), 3u);
  EXPECT_EQ(r.new_vertices(), 3u);
  EXPECT_EQ(m.vertex_count(), 54u);
  const Analysis a = analysed(std::move(m));
  EXPECT_TRUE(a.validation().valid());
  EXPECT_EQ(a.validation().euler_boundary, (std::vector<std::int64_t>{2, 2}));
  EXPECT_EQ(a.base_complex().component_count(), 2u);
  EXPECT_EQ(a.fine_dual().sheet_count(), 12u);
}

TEST(Unglue, SlitGridOpensIntoANotch) {
  // 4 x 4 x 2 grid (75 vertices), slit at x = 2 over 0 <= y <= 2: the generator adds one copy of
  // (2, 1, z) for z = 0..2 (78 vertices); unglue splits the mouth (2, 0, z), 3 more (81). The
  // result is one block with a notch: one boundary sphere, volume Euler characteristic 1.
  // Sheets: 4 across x, the 2 layers across y below the tip each cut in two (2 * 2), the 2
  // layers above it whole, 2 across z: 4 + 4 + 2 + 2 = 12. The tip line (2, 2, z), a boundary
  // edge in four hexes, starts three separation patches (x = 2 beyond the tip, y = 2 on either
  // side), which cut the block into 4 base-complex components.
  HexMesh m = make_slit_grid(4, 4, 2, 2, 2);
  ASSERT_EQ(m.vertex_count(), 78u);
  const UnglueReport r = unglue(m);
  auto id = [](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return i + 5 * (j + 5 * k); };
  EXPECT_EQ(r.split, (std::vector<std::uint32_t>{id(2, 0, 0), id(2, 0, 1), id(2, 0, 2)}));
  EXPECT_EQ(r.copies.items, (std::vector<std::uint32_t>{78, 79, 80}));
  const Analysis a = analysed(std::move(m));
  EXPECT_TRUE(a.validation().valid());
  EXPECT_EQ(a.validation().euler_boundary, (std::vector<std::int64_t>{2}));
  EXPECT_EQ(a.validation().euler_volume, 1);
  EXPECT_EQ(a.fine_dual().sheet_count(), 12u);
  EXPECT_EQ(a.base_complex().component_count(), 4u);
}

TEST(Unglue, SlitThroughTheWholeGridLeavesTwoBlocks) {
  // Depth = ny: both ends of the slit are glued mouths, 2 * 3 vertices split; the halves
  // x < 2 and x > 2 come apart: 2 components, sheets 4 across x, 4 * 2 across y, 2 * 2 across z.
  HexMesh m = make_slit_grid(4, 4, 2, 2, 4);
  const UnglueReport r = unglue(m);
  EXPECT_EQ(r.split.size(), 6u);
  const Analysis a = analysed(std::move(m));
  EXPECT_TRUE(a.validation().valid());
  EXPECT_EQ(a.validation().euler_boundary, (std::vector<std::int64_t>{2, 2}));
  EXPECT_EQ(a.fine_dual().sheet_count(), 16u);
  EXPECT_EQ(a.base_complex().component_count(), 2u);
}

TEST(Unglue, ThreeBlocksPairwiseGluedAlongEdges) {
  // Voxels (0,0,0), (1,1,0) and (0,1,1), unsubdivided, meet pairwise along the edges from the
  // lattice point (1,1,1) to (1,1,0), (0,1,1) and (1,2,1): 3 seam edges; (1,1,1) is in all three
  // cubes and the other three ends in two, so 24 - 2 - 3 = 19 vertices. Unglue gives (1,1,1) two
  // copies and the others one: 4 split, 5 new, 24 vertices (three separate cubes).
  HexMesh m = make_polycube({{0, 0, 0}, {1, 1, 0}, {0, 1, 1}}, 1);
  ASSERT_EQ(m.vertex_count(), 19u);
  const SeamReport s = find_seams(m);
  EXPECT_EQ(s.edges.size(), 3u);
  EXPECT_EQ(s.max_fans(), 3u);
  EXPECT_NE(describe_seams(s).find("4 vertices whose hexes form 2 to 3 separate fans"), std::string::npos);
  const UnglueReport r = unglue(m);
  EXPECT_EQ(r.split.size(), 4u);
  EXPECT_EQ(r.new_vertices(), 5u);
  EXPECT_EQ(m.vertex_count(), 24u);
  for (std::size_t i = 0; i < r.split.size(); ++i) {
    const Point3 p = m.point(VertexId(r.split[i]));
    EXPECT_EQ(r.copies[i].size(), p.x == 1 && p.y == 1 && p.z == 1 ? 2u : 1u);
  }
  const Analysis a = analysed(std::move(m));
  EXPECT_EQ(a.validation().euler_boundary, (std::vector<std::int64_t>{2, 2, 2}));
}

TEST(Unglue, RerunsAgreeAndASecondPassSplitsNothing) {
  HexMesh a = make_slit_grid(5, 4, 3, 2, 3), b = a;
  EXPECT_EQ(unglue(a).copies.items, unglue(b).copies.items);
  EXPECT_EQ(a, b);
  // A second pass finds nothing left to split.
  EXPECT_TRUE(unglue(a).split.empty());
}

}  // namespace
}  // namespace hexproof
