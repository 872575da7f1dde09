#include "validators/vertex_star.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "reference/mesh/reference_cell.h"
#include "support/test_meshes.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof::validators {
namespace {

bool face_has(int f, int v) {
  for (auto x : cell::kFaceVertices[f]) {
    if (x == v) return true;
  }
  return false;
}

// Corner tables: edge k joins the corner to neighbour k; face k holds the corner and neighbours
// k and k+1.
TEST(VertexStar, CornerTables) {
  const CornerTables& t = corner_tables();
  for (int c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k) {
      const auto& ev = cell::kEdgeVertices[t.edges[c][k]];
      const int n = cell::kCornerNeighbours[c][k];
      EXPECT_TRUE((ev[0] == c && ev[1] == n) || (ev[0] == n && ev[1] == c)) << c << " " << k;
      const int f = t.faces[c][k];
      EXPECT_TRUE(face_has(f, c) && face_has(f, n) && face_has(f, cell::kCornerNeighbours[c][(k + 1) % 3]));
    }
  }
}

// The interior vertex of a 2x2x2 grid: 8 triangles, 12 link edges each used twice, 6 link
// vertices: an octahedron.
TEST(VertexStar, GridCentreIsOctahedron) {
  const HexMesh m = make_grid(2, 2, 2);
  const Topology t = Topology::build(m);
  VertexStar star;
  ASSERT_TRUE(star.gather(m, t, VertexId(13)));
  EXPECT_EQ(star.triangles().size(), 8u);
  EXPECT_EQ(star.link_edges().size(), 12u);
  EXPECT_EQ(star.link_vertices().size(), 6u);
  for (const LinkEdge& le : star.link_edges()) {
    EXPECT_EQ(le.uses, 2u);
    EXPECT_LT(le.a, le.b);
  }
  detail::UnionFind uf;
  std::vector<std::uint32_t> degree;
  EXPECT_EQ(boundary_star_shape(star, t, uf, degree).boundary_faces, 0u);
}

// A grid corner: one triangle, three boundary link edges forming one cycle.
TEST(VertexStar, GridCornerBoundaryIsOneCycle) {
  const HexMesh m = make_grid(2, 2, 2);
  const Topology t = Topology::build(m);
  VertexStar star;
  ASSERT_TRUE(star.gather(m, t, VertexId(0)));
  detail::UnionFind uf;
  std::vector<std::uint32_t> degree;
  const BoundaryStarShape s = boundary_star_shape(star, t, uf, degree);
  EXPECT_EQ(s.boundary_faces, 3u);
  EXPECT_TRUE(s.one_cycle());
}

TEST(VertexStar, RefusesRepeatedVertexAndStrayVertex) {
  HexMesh m = testing::single_hex();
  m.hex_vertices[6] = m.hex_vertices[0];
  const Topology t = Topology::build(m);
  VertexStar star;
  EXPECT_FALSE(star.gather(m, t, VertexId(0)));
  EXPECT_FALSE(star.gather(m, t, VertexId(6)));  // no hex uses it any more
  EXPECT_TRUE(star.gather(m, t, VertexId(1)));
}

}  // namespace
}  // namespace hexproof::validators
