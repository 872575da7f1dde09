#include "reference/singularity/singularity_graph.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "generators/extrude.h"
#include "generators/grid.h"
#include "generators/polycube.h"
#include "generators/tets_to_hexes.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

std::size_t curves_with(const SingularityGraph& g, std::uint32_t valence, bool boundary) {
  std::size_t n = 0;
  for (std::uint32_t c = 0; c < g.curve_count(); ++c)
    n += g.curve(c).valence == valence && g.curve(c).on_boundary == boundary;
  return n;
}

// Box: the 12 box edges are boundary edges with one hex (valence 1); each is one curve of n
// edges between two of the 8 box corners, which have three irregular edges each.
TEST(SingularityGraph, BoxGridHasTwelveValenceOneCurves) {
  const std::uint32_t n = 3;
  const HexMesh m = make_grid(n, n, n);
  const Topology t = Topology::build(m);
  const SingularityGraph g = SingularityGraph::build(t);
  EXPECT_EQ(g.irregular_edges().size(), 12u * n);
  EXPECT_EQ(g.singular_vertices().size(), 8u);
  ASSERT_EQ(g.curve_count(), 12u);
  EXPECT_EQ(curves_with(g, 1, true), 12u);
  for (std::uint32_t c = 0; c < 12; ++c) {
    EXPECT_FALSE(g.curve(c).closed);
    EXPECT_EQ(g.curve_edges(c).size(), n);
    EXPECT_EQ(g.curve_vertices(c).size(), n + 1);
    EXPECT_TRUE(g.vertex_singular(g.curve(c).front));
    EXPECT_TRUE(g.vertex_singular(g.curve(c).back));
    EXPECT_LT(g.curve(c).front, g.curve(c).back);  // canonical direction
  }
}

// Ring of blocks: the 4 edges along the ring at the cross-section corners close up into 4
// closed valence-1 curves with no singular vertex.
TEST(SingularityGraph, RingHasFourClosedCurves) {
  const HexMesh m = testing::hex_ring(6);
  const Topology t = Topology::build(m);
  const SingularityGraph g = SingularityGraph::build(t);
  EXPECT_EQ(g.singular_vertices().size(), 0u);
  ASSERT_EQ(g.curve_count(), 4u);
  for (std::uint32_t c = 0; c < 4; ++c) {
    EXPECT_TRUE(g.curve(c).closed);
    EXPECT_EQ(g.curve_edges(c).size(), 6u);
    EXPECT_EQ(g.curve_vertices(c).size(), 6u);
    EXPECT_EQ(g.curve(c).front, g.curve(c).back);
  }
}

// L of three cubes: the outline of the L has 6 sides on top, 6 at the bottom and 6 vertical
// edges, of which one (the re-entrant corner) is concave with valence 3: 18 curves, 12
// singular vertices (the outline corners, three irregular edges each).
TEST(SingularityGraph, LShapeHasOneConcaveCurve) {
  const HexMesh m = make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2);
  const Topology t = Topology::build(m);
  const SingularityGraph g = SingularityGraph::build(t);
  EXPECT_EQ(g.curve_count(), 18u);
  EXPECT_EQ(curves_with(g, 3, true), 1u);
  EXPECT_EQ(curves_with(g, 1, true), 17u);
  EXPECT_EQ(g.singular_vertices().size(), 12u);
}

// Extruded k-gon fan: the centre column is an interior edge chain of valence k whose ends lie
// on the bottom and top faces (singular by the boundary rule), the middle vertex is interior.
TEST(SingularityGraph, ExtrudedFanHasInteriorCurveOfValenceK) {
  for (std::uint32_t k : {3u, 5u, 6u}) {
    const HexMesh m = extrude(polygon_fan(k), 2);
    const Topology t = Topology::build(m);
    const SingularityGraph g = SingularityGraph::build(t);
    ASSERT_EQ(curves_with(g, k, false), 1u) << k;
    for (std::uint32_t c = 0; c < g.curve_count(); ++c) {
      if (g.curve(c).on_boundary) continue;
      EXPECT_EQ(g.curve_edges(c).size(), 2u);
      EXPECT_FALSE(g.curve(c).closed);
      EXPECT_TRUE(t.vertex_on_boundary(g.curve(c).front));
      EXPECT_TRUE(t.vertex_on_boundary(g.curve(c).back));
    }
  }
}

// Two tets sharing a face, each split into 4 hexes (worked by hand in the comment):
// irregular edges: the 6 bipyramid edges not on the shared triangle lie in one tet, so their
// 12 halves have valence 1; each tet centroid g has 4 interior edges of valence 3 to its face
// centroids. Singular vertices: the two apexes (3 valence-1 edges), g1 and g2 (4 edges), and
// the 6 boundary face centroids (boundary end of an interior irregular edge) = 10. The shared
// face centroid has exactly two valence-3 edges and is passed through. Curves: apex-to-apex
// through each of the 3 shared corners (3 boundary curves of 4 edges), 6 centroid-to-face
// curves and g1-g2 through the shared centroid (7 interior curves).
TEST(SingularityGraph, TwoSplitTetsWorkedByHand) {
  const std::vector<double> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1, 0.3, 0.3, -1};
  const HexMesh m = split_tets(p, {0, 1, 2, 3, 0, 2, 1, 4});
  ASSERT_EQ(m.hex_count(), 8u);
  const Topology t = Topology::build(m);
  const SingularityGraph g = SingularityGraph::build(t);
  std::size_t boundary_v1 = 0, interior_v3 = 0;
  for (EdgeId e : g.irregular_edges()) {
    boundary_v1 += t.edge_on_boundary(e) && t.edge_valence(e) == 1;
    interior_v3 += !t.edge_on_boundary(e) && t.edge_valence(e) == 3;
  }
  EXPECT_EQ(boundary_v1, 12u);
  EXPECT_EQ(interior_v3, 8u);
  EXPECT_EQ(g.irregular_edges().size(), 20u);
  EXPECT_EQ(g.singular_vertices().size(), 10u);
  EXPECT_EQ(curves_with(g, 1, true), 3u);
  EXPECT_EQ(curves_with(g, 3, false), 7u);
  EXPECT_EQ(g.curve_count(), 10u);
}

}  // namespace
}  // namespace hexproof
