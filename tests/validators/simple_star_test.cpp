#include "validators/simple_star.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "generators/grid.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof::validators {
namespace {

// VertexStar's answers for v: the reference the shortcut must reproduce.
SimpleStarAnswer gathered_answer(const HexMesh& m, const Topology& t, VertexId v) {
  VertexStar star;
  EXPECT_TRUE(star.gather(m, t, v));
  detail::UnionFind uf;
  std::vector<std::uint32_t> scratch;
  SimpleStarAnswer a;
  a.link_ok = link_is_sphere_or_disk(star, t, uf, scratch);
  const auto edges = star.link_edges();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) a.has_doublet |= edges[i].a == edges[j].a && edges[i].b == edges[j].b;
  }
  return a;
}

// Every used vertex of m gets the same answers both ways; returns how many links failed, so
// that each test can say its mesh has the defect it is meant to exercise.
std::size_t expect_same_answers(const HexMesh& m) {
  const Topology t = Topology::build(m);
  SimpleStar simple;
  std::size_t bad_links = 0;
  for (std::uint32_t v = 0; v < m.vertex_count(); ++v) {
    if (t.vertex_hexes(VertexId(v)).empty()) continue;
    const SimpleStarAnswer want = gathered_answer(m, t, VertexId(v));
    const SimpleStarAnswer got = simple.test(m, t, VertexId(v));
    EXPECT_EQ(got.link_ok, want.link_ok) << "vertex " << v;
    EXPECT_EQ(got.has_doublet, want.has_doublet) << "vertex " << v;
    bad_links += !want.link_ok;
  }
  return bad_links;
}

TEST(SimpleStar, GridsHaveGoodLinks) {
  EXPECT_EQ(expect_same_answers(make_grid(3, 2, 4)), 0u);
  EXPECT_EQ(expect_same_answers(testing::hex_ring(5)), 0u);
}

TEST(SimpleStar, PinchedAndNonManifoldMeshes) {
  EXPECT_EQ(expect_same_answers(testing::cubes_sharing_vertex()), 1u);
  EXPECT_GT(expect_same_answers(testing::cubes_sharing_edge()), 0u);
  EXPECT_GT(expect_same_answers(testing::three_hexes_on_one_face()), 0u);
}

TEST(SimpleStar, DoubletsAgree) { expect_same_answers(testing::doublet()); }

// Links built by hand: the octahedron (a sphere), a torus (chi 0), and a sphere next to a torus
// (chi 2 but two components: only the connectivity test rejects it).
TEST(SimpleStar, HandBuiltLinks) {
  EXPECT_EQ(expect_same_answers(testing::star_from_link(testing::octahedron_link())), 0u);
  EXPECT_EQ(expect_same_answers(testing::star_from_link(testing::torus_link())), 1u);
  std::vector<testing::LinkTriangle> both = testing::octahedron_link();
  for (testing::LinkTriangle t : testing::torus_link()) {
    for (std::uint32_t& x : t.vertices) x += 100;  // separate link vertices
    both.push_back(t);
  }
  EXPECT_EQ(expect_same_answers(testing::star_from_link(both)), 1u);
}

}  // namespace
}  // namespace hexproof::validators
