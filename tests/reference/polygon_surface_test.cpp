#include "reference/dual_surface/polygon_surface.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace hexproof {
namespace {

detail::Csr<std::uint32_t> rows(const std::vector<std::vector<std::uint32_t>>& faces) {
  detail::Csr<std::uint32_t> c;
  for (const auto& f : faces) {
    for (std::uint32_t v : f) c.push_row_item(v);
    c.close_row();
  }
  return c;
}

std::vector<std::array<std::uint32_t, 2>> edge_list(const PolygonSurface& s) {
  std::vector<std::array<std::uint32_t, 2>> out;
  for (SurfaceEdgeId e : s.edges()) out.push_back({s.edge_vertices(e)[0].value, s.edge_vertices(e)[1].value});
  return out;
}

std::vector<std::uint32_t> as_vector(std::span<const std::uint32_t> s) { return {s.begin(), s.end()}; }

// Two quads side by side, given out of vertex order (the second face first): edges are numbered
// by their sorted vertex pair whatever the order of faces and sides, and each face lists its
// sides' edges in its own corner order.
//   3 --- 2 --- 5
//   |  1  |  0  |
//   0 --- 1 --- 4
TEST(PolygonSurface, EdgesAreNumberedBySortedVertexPair) {
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0};
  const PolygonSurface s = PolygonSurface::build(points, rows({{1, 4, 5, 2}, {0, 1, 2, 3}}));
  EXPECT_EQ(edge_list(s), (std::vector<std::array<std::uint32_t, 2>>{{0, 1}, {0, 3}, {1, 2}, {1, 4}, {2, 3}, {2, 5}, {4, 5}}));
  EXPECT_EQ(as_vector(s.face_edges(0)), (std::vector<std::uint32_t>{3, 6, 5, 2}));
  EXPECT_EQ(as_vector(s.face_edges(1)), (std::vector<std::uint32_t>{0, 2, 4, 1}));
  // The shared edge 1-2 has both faces, increasing; the others one.
  EXPECT_EQ(as_vector(s.edge_faces(SurfaceEdgeId(2))), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(as_vector(s.edge_faces(SurfaceEdgeId(6))), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(s.boundary_edge_count(), 6u);
  EXPECT_EQ(s.euler_characteristic(), 1);
  EXPECT_EQ(as_vector(s.vertex_edges(SurfaceVertexId(1))), (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_EQ(as_vector(s.vertex_faces(SurfaceVertexId(2))), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_TRUE(s.orientable());
}

// Side keys tell apart two edges on the same vertex pair (a block glued to itself: two patches
// between the same two links), and the smaller key comes first; a face using one edge twice
// is listed twice on it.
TEST(PolygonSurface, SideKeysSplitEdgesOnOneVertexPair) {
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  // One quad 0-1-2-3 and a second face 1-0-3-2 whose side 1-0 crosses another patch (key 9).
  const PolygonSurface s =
      PolygonSurface::build(points, rows({{0, 1, 2, 3}, {1, 0, 3, 2}}), {5, 5, 5, 5, 9, 5, 5, 5});
  EXPECT_EQ(edge_list(s), (std::vector<std::array<std::uint32_t, 2>>{{0, 1}, {0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  EXPECT_EQ(as_vector(s.face_edges(1)), (std::vector<std::uint32_t>{1, 2, 4, 3}));
  EXPECT_EQ(as_vector(s.edge_faces(SurfaceEdgeId(0))), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(as_vector(s.edge_faces(SurfaceEdgeId(1))), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(as_vector(s.edge_faces(SurfaceEdgeId(3))), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(s.boundary_edge_count(), 2u);
  // A face visiting one edge twice (a pinched quad 0-1-0-2): the edge lists it twice.
  const PolygonSurface pinched = PolygonSurface::build({0, 0, 0, 1, 0, 0, 0, 1, 0}, rows({{0, 1, 0, 2}}));
  EXPECT_EQ(edge_list(pinched), (std::vector<std::array<std::uint32_t, 2>>{{0, 1}, {0, 2}}));
  EXPECT_EQ(as_vector(pinched.edge_faces(SurfaceEdgeId(0))), (std::vector<std::uint32_t>{0, 0}));
  EXPECT_EQ(as_vector(pinched.face_edges(0)), (std::vector<std::uint32_t>{0, 0, 1, 1}));
}

}  // namespace
}  // namespace hexproof
