#include "validators/simple_star.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "generators/grid.h"
#include "support/test_meshes.h"
#include "validators/damaged_grid.h"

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

// What expect_same_answers saw.
struct Compared {
  std::size_t disagreements = 0;  // answers that differ from the gathered star's
  std::size_t bad_links = 0;  // vertices whose link is not a sphere or disk
  std::size_t interior = 0;   // vertices that test_interior answered too
  std::size_t small_interior = 0;  // of those, vertices test_small_interior answered
  std::size_t interior_doublets = 0;  // of those, vertices with a face doublet
};

// Compares the answers of the gathered star and of each of SimpleStar's paths that applies, at
// every used vertex of m; returns what it saw, so that each test can say its mesh has the defect
// it is meant to exercise.
Compared compare_answers(const HexMesh& m) {
  const Topology t = Topology::build(m);
  SimpleStar simple;
  Compared seen;
  for (std::uint32_t v = 0; v < m.vertex_count(); ++v) {
    const VertexId vid(v);
    if (t.vertex_hexes(vid).empty()) continue;
    const SimpleStarAnswer want = gathered_answer(m, t, vid);
    std::vector<SimpleStarAnswer> got{simple.test(m, t, vid), simple.test_general(m, t, vid)};
    if (t.is_manifold() && !t.vertex_on_boundary(vid)) {
      got.push_back(simple.test_interior(m, t, vid));
      got.push_back(simple.test_interior_any_size(m, t, vid));
      if (const auto small = simple.test_small_interior(m, t, vid)) {
        got.push_back(*small);
        ++seen.small_interior;
      }
      ++seen.interior;
      seen.interior_doublets += want.has_doublet;
    }
    for (const SimpleStarAnswer& a : got) {
      seen.disagreements += a.link_ok != want.link_ok || a.has_doublet != want.has_doublet;
    }
    seen.bad_links += !want.link_ok;
  }
  return seen;
}

Compared expect_same_answers(const HexMesh& m) {
  const Compared seen = compare_answers(m);
  EXPECT_EQ(seen.disagreements, 0u);
  return seen;
}

// A link with `ring` vertices around an equator and two poles (a sphere with ring + 2 link
// vertices), numbered from `first`.
std::vector<testing::LinkTriangle> bipyramid_link(std::uint32_t ring, std::uint32_t first = 0) {
  std::vector<testing::LinkTriangle> out;
  const std::uint32_t top = first + ring, bottom = first + ring + 1;
  for (std::uint32_t i = 0; i < ring; ++i) {
    const std::uint32_t a = first + i, b = first + (i + 1) % ring;
    out.push_back({{top, a, b}});
    out.push_back({{bottom, b, a}});
  }
  return out;
}

// A sphere of four triangles on link vertices 0..3 (plus `first`) where two link edges, labelled
// apart, both join 0 and 1: a face doublet at the centre.
std::vector<testing::LinkTriangle> doublet_sphere_link(std::uint32_t first = 0) {
  constexpr std::uint32_t kAny = testing::LinkTriangle::kByEnds;
  const std::uint32_t a = first, b = first + 1, c = first + 2, d = first + 3;
  const std::uint32_t l1 = 1 + first, l2 = 2 + first;
  return {{{a, b, c}, {l1, kAny, kAny}},
          {{b, a, c}, {l2, kAny, kAny}},
          {{b, a, d}, {l1, kAny, kAny}},
          {{a, b, d}, {l2, kAny, kAny}}};
}

std::vector<testing::LinkTriangle> joined(std::vector<testing::LinkTriangle> a, const std::vector<testing::LinkTriangle>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(SimpleStar, GridsHaveGoodLinks) {
  const Compared grid = expect_same_answers(make_grid(3, 2, 4));
  EXPECT_EQ(grid.bad_links, 0u);
  EXPECT_EQ(grid.interior, 2u * 1 * 3);  // the grid's interior vertices
  EXPECT_EQ(expect_same_answers(testing::hex_ring(5)).bad_links, 0u);
}

TEST(SimpleStar, PinchedAndNonManifoldMeshes) {
  EXPECT_EQ(expect_same_answers(testing::cubes_sharing_vertex()).bad_links, 1u);
  EXPECT_GT(expect_same_answers(testing::cubes_sharing_edge()).bad_links, 0u);
  EXPECT_GT(expect_same_answers(testing::three_hexes_on_one_face()).bad_links, 0u);
}

TEST(SimpleStar, DoubletsAgree) { expect_same_answers(testing::doublet()); }

// Links built by hand, each the only interior vertex (the centre) of a manifold star: the
// octahedron (a sphere), a torus (chi 0), a sphere next to a torus (chi 2 but two components:
// only the connectivity test rejects it), two spheres (chi 4), spheres with more link vertices
// than the shortcuts' bit sets hold (16 fit, 17 and 66 do not), and a sphere with a face doublet.
TEST(SimpleStar, HandBuiltLinks) {
  struct Case {
    const char* name;
    std::vector<testing::LinkTriangle> link;
    std::size_t bad, doublets;
    bool small;  // at most 16 link vertices: test_small_interior answers
  };
  std::vector<testing::LinkTriangle> sphere_and_torus = testing::octahedron_link();
  for (testing::LinkTriangle t : testing::torus_link()) {
    for (std::uint32_t& x : t.vertices) x += 100;  // separate link vertices
    sphere_and_torus.push_back(t);
  }
  const std::vector<Case> cases{
      {"octahedron", testing::octahedron_link(), 0, 0, true},
      {"torus", testing::torus_link(), 1, 0, true},
      {"sphere and torus", sphere_and_torus, 1, 0, true},
      {"two spheres", joined(testing::octahedron_link(), bipyramid_link(4, 10)), 1, 0, true},
      {"16 link vertices", bipyramid_link(14), 0, 0, true},
      {"17 link vertices", bipyramid_link(15), 0, 0, false},
      {"66 link vertices", bipyramid_link(64), 0, 0, false},
      {"66 link vertices and a second sphere", joined(bipyramid_link(64), bipyramid_link(5, 100)), 1, 0, false},
      {"doublet sphere", doublet_sphere_link(), 0, 1, true},
      {"doublet sphere beside 17 link vertices", joined(bipyramid_link(15), doublet_sphere_link(50)), 1, 1, false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Compared seen = expect_same_answers(testing::star_from_link(c.link));
    EXPECT_EQ(seen.interior, 1u);  // the centre took test_interior's path too
    EXPECT_EQ(seen.bad_links, c.bad);
    EXPECT_EQ(seen.interior_doublets, c.doublets);
    EXPECT_EQ(seen.small_interior, c.small ? 1u : 0u);
  }
}

RC_GTEST_PROP(SimpleStar, AgreesWithTheGatheredStarOnDamagedGrids, ()) {
  RC_ASSERT(compare_answers(testing::damaged_grid(/*repeats=*/false)).disagreements == 0u);
}

}  // namespace
}  // namespace hexproof::validators
