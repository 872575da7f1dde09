#include "reference/base_complex/base_complex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "generators/extrude.h"
#include "generators/grid.h"
#include "generators/polycube.h"
#include "generators/relabel.h"
#include "generators/tets_to_hexes.h"
#include "support/analysis.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::analyse;
using testing::Analysis;

std::int64_t euler(const BaseComplex& bc) {
  return static_cast<std::int64_t>(bc.corner_count()) - static_cast<std::int64_t>(bc.link_count()) +
         static_cast<std::int64_t>(bc.patch_count()) - static_cast<std::int64_t>(bc.component_count());
}

// Invariants every base complex satisfies: each hex in exactly one component, the component
// hex lists partition the hexes, each complex face in exactly one patch, each patch has two
// sides (or one and the boundary) agreeing on all its faces.
void expect_invariants(const Analysis& a) {
  std::size_t hexes = 0;
  for (std::uint32_t c = 0; c < a.bc.component_count(); ++c) {
    for (HexId h : a.bc.component_hexes(c)) EXPECT_EQ(a.bc.component_of_hex(h), c);
    hexes += a.bc.component_hexes(c).size();
  }
  EXPECT_EQ(hexes, a.mesh.hex_count());
  std::size_t faces = 0;
  for (std::uint32_t p = 0; p < a.bc.patch_count(); ++p) {
    faces += a.bc.patch_faces(p).size();
    const auto sides = a.bc.patch_components(p);
    for (FaceId f : a.bc.patch_faces(p)) {
      EXPECT_EQ(a.bc.patch_of_face(f), p);
      EXPECT_EQ(a.topo.face_on_boundary(f), sides[1] == BaseComplex::kBoundarySide);
    }
  }
  EXPECT_EQ(faces, a.bc.complex_face_count());
  for (std::uint32_t f = 0; f < a.topo.face_count(); ++f) {
    if (a.topo.face_on_boundary(FaceId(f))) {
      EXPECT_TRUE(a.bc.face_in_complex(FaceId(f)));
    }
  }
}

// Box: no separation surface; the boundary is 6 patches bounded by the 12 box edges.
TEST(BaseComplex, BoxGridIsOneCube) {
  const Analysis a = analyse(make_grid(3, 4, 2));
  expect_invariants(a);
  EXPECT_EQ(a.bc.separation_face_count(), 0u);
  EXPECT_EQ(a.bc.corner_count(), 8u);
  EXPECT_EQ(a.bc.link_count(), 12u);
  EXPECT_EQ(a.bc.patch_count(), 6u);
  ASSERT_EQ(a.bc.component_count(), 1u);
  const ComponentInfo& c = a.bc.component(0);
  EXPECT_EQ(c.kind, ComponentKind::kCube);
  EXPECT_EQ(c.corners, 8u);
  EXPECT_EQ(c.directions, 3u);
  EXPECT_FALSE(c.touches_itself);
  for (std::uint32_t d = 0; d < 3; ++d) EXPECT_EQ(a.bc.component_direction_links(0, d).size(), 4u);
  EXPECT_EQ(euler(a.bc), 1);  // a ball
  // The links of one direction are the box edges along one axis: same length.
  for (std::uint32_t d = 0; d < 3; ++d) {
    const auto links = a.bc.component_direction_links(0, d);
    for (std::uint32_t l : links) EXPECT_EQ(a.bc.link_edges(l).size(), a.bc.link_edges(links[0]).size());
  }
}

// L of three cubes (n = 2): the concave edge sends two separation planes (2 n^2 = 8 faces) to
// the boundary, cutting the L into its 3 cubes. Corners: the 12 outline corners plus the 4
// points where the two planes meet the top and bottom outline. Links 28 and patches 16 follow
// from the three cubes sharing 2 faces (see docs/definitions.md); V - E + F - H = 1.
// The corner rule without a bend case (docs/definitions.md, "Base complex"), worked by hand on
// two hexes side by side (x in [0, 2]). At (1, 0, 0) the only complex edges are the two convex
// x edges, which run straight on (no face holds both): not a corner. At (0, 0, 0) the three
// convex edges of the single hex meet: each two share a face of that hex, whose corner brings
// the third, so a bend never comes alone.
TEST(BaseComplex, TwoComplexEdgesSharingAFaceBringAThird) {
  const Analysis a = analyse(make_grid(2, 1, 1));
  auto vertex_at = [&](double x, double y, double z) {
    for (std::uint32_t v = 0; v < a.mesh.vertex_count(); ++v) {
      const Point3 p = a.mesh.point(VertexId(v));
      if (p.x == x && p.y == y && p.z == z) return VertexId(v);
    }
    ADD_FAILURE() << "no vertex at " << x << ", " << y << ", " << z;
    return VertexId(0);
  };
  auto complex_edges_at = [&](VertexId v) {
    std::vector<EdgeId> out;
    for (std::uint32_t e = 0; e < a.topo.edge_count(); ++e) {
      const auto ends = a.topo.edge_vertices(EdgeId(e));
      if ((ends[0] == v || ends[1] == v) && a.bc.edge_in_complex(EdgeId(e))) out.push_back(EdgeId(e));
    }
    return out;
  };
  auto faces_holding = [&](EdgeId e1, EdgeId e2) {
    std::size_t n = 0;
    for (std::uint32_t f = 0; f < a.topo.face_count(); ++f) {
      const auto fe = a.topo.face_edges(FaceId(f));
      n += std::count(fe.begin(), fe.end(), e1) && std::count(fe.begin(), fe.end(), e2);
    }
    return n;
  };
  const VertexId middle = vertex_at(1, 0, 0);
  const std::vector<EdgeId> straight = complex_edges_at(middle);
  ASSERT_EQ(straight.size(), 2u);
  for (EdgeId e : straight) EXPECT_EQ(a.topo.edge_valence(e), 1u);
  EXPECT_EQ(faces_holding(straight[0], straight[1]), 0u);
  EXPECT_FALSE(a.bc.vertex_is_corner(middle));
  const VertexId origin = vertex_at(0, 0, 0);
  const std::vector<EdgeId> three = complex_edges_at(origin);
  ASSERT_EQ(three.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(faces_holding(three[i], three[(i + 1) % 3]), 1u);
  EXPECT_TRUE(a.bc.vertex_is_corner(origin));
  // The middle vertex's two straight edges form one link through it.
  EXPECT_EQ(a.bc.link_of_edge(straight[0]), a.bc.link_of_edge(straight[1]));
}

TEST(BaseComplex, LShapeHasThreeComponents) {
  const Analysis a = analyse(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2));
  expect_invariants(a);
  EXPECT_EQ(a.bc.separation_face_count(), 8u);
  EXPECT_EQ(a.bc.component_count(), 3u);
  EXPECT_EQ(a.bc.corner_count(), 16u);
  EXPECT_EQ(a.bc.link_count(), 28u);
  EXPECT_EQ(a.bc.patch_count(), 16u);
  EXPECT_EQ(euler(a.bc), 1);
  for (std::uint32_t c = 0; c < 3; ++c) {
    EXPECT_EQ(a.bc.component(c).kind, ComponentKind::kCube) << a.bc.component(c).reason;
    EXPECT_EQ(a.bc.component_hexes(c).size(), 8u);
  }
}

// Plus of five cubes (n = 2): 4 concave edges, 4 separation planes of n^2 faces, 5 cubes;
// corners 8 + 16 = 24, links 60 - 20 + 4 = 44 (inclusion-exclusion over the cubes' edges),
// patches 30 - 4 = 26.
TEST(BaseComplex, PlusShapeHasFiveComponents) {
  const Analysis a = analyse(make_polycube({{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 0}}, 2));
  expect_invariants(a);
  EXPECT_EQ(a.bc.separation_face_count(), 16u);
  EXPECT_EQ(a.bc.component_count(), 5u);
  EXPECT_EQ(a.bc.corner_count(), 24u);
  EXPECT_EQ(a.bc.link_count(), 44u);
  EXPECT_EQ(a.bc.patch_count(), 26u);
  EXPECT_EQ(euler(a.bc), 1);
}

// Ring: one component with no corner; 4 annular patches bounded by the 4 closed links; the
// cells are not all discs, so the Euler identity does not apply (0 - 4 + 4 - 1 = -1, while
// the solid torus has characteristic 0).
TEST(BaseComplex, RingIsOneRingComponent) {
  const Analysis a = analyse(testing::hex_ring(8));
  expect_invariants(a);
  EXPECT_EQ(a.bc.corner_count(), 0u);
  EXPECT_EQ(a.bc.link_count(), 4u);
  for (std::uint32_t l = 0; l < 4; ++l) EXPECT_TRUE(a.bc.link(l).closed);
  EXPECT_EQ(a.bc.patch_count(), 4u);
  ASSERT_EQ(a.bc.component_count(), 1u);
  EXPECT_EQ(a.bc.component(0).kind, ComponentKind::kRing);
  EXPECT_EQ(a.bc.component(0).corners, 0u);
  EXPECT_EQ(a.bc.component(0).directions, 3u);
  // All four closed links run around the ring: one direction holds all of them.
  std::size_t max_links = 0;
  for (std::uint32_t d = 0; d < 3; ++d) max_links = std::max(max_links, a.bc.component_direction_links(0, d).size());
  EXPECT_EQ(max_links, 4u);
}

// Extruded k-fan: the interior valence-k column sends k separation surfaces to the boundary,
// giving k components (one hex column each, 2 layers).
TEST(BaseComplex, ExtrudedFanHasKComponents) {
  for (std::uint32_t k : {3u, 5u}) {
    const Analysis a = analyse(extrude(polygon_fan(k), 2));
    expect_invariants(a);
    EXPECT_EQ(a.bc.component_count(), k);
    for (std::uint32_t c = 0; c < k; ++c) {
      EXPECT_EQ(a.bc.component(c).kind, ComponentKind::kCube);
      EXPECT_EQ(a.bc.component_hexes(c).size(), 2u);
    }
    EXPECT_EQ(euler(a.bc), 1);
  }
}

// Two split tets: the 3 quads on the shared triangle are not separation faces (no irregular
// edge reaches them and the traced surfaces cross the interface), so each shared-corner hex
// pair is one component: 3 pairs + 2 apex hexes = 5 components.
TEST(BaseComplex, TwoSplitTetsHaveFiveComponents) {
  const std::vector<double> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1, 0.3, 0.3, -1};
  const Analysis a = analyse(split_tets(p, {0, 1, 2, 3, 0, 2, 1, 4}));
  expect_invariants(a);
  ASSERT_EQ(a.bc.component_count(), 5u);
  std::vector<std::size_t> sizes;
  for (std::uint32_t c = 0; c < 5; ++c) sizes.push_back(a.bc.component_hexes(c).size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 1, 2, 2, 2}));
  for (std::uint32_t c = 0; c < 5; ++c)
    EXPECT_EQ(a.bc.component(c).kind, ComponentKind::kCube) << a.bc.component(c).reason;
  EXPECT_EQ(euler(a.bc), 1);
}

// Relabelling vertices, hexes and each hex's corner numbering changes no count and maps
// components onto components (same multiset of sizes, same hex sets up to the relabelling).
TEST(BaseComplex, RelabellingMapsComponentsToComponents) {
  const HexMesh m = make_polycube({{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 1}, {1, 2, 0}}, 2);
  const Analysis a = analyse(m);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Relabelling r;
    const Analysis b = analyse(relabel(m, seed, &r));
    ASSERT_EQ(a.bc.component_count(), b.bc.component_count());
    EXPECT_EQ(a.bc.corner_count(), b.bc.corner_count());
    EXPECT_EQ(a.bc.link_count(), b.bc.link_count());
    EXPECT_EQ(a.bc.patch_count(), b.bc.patch_count());
    EXPECT_EQ(a.sing.curve_count(), b.sing.curve_count());
    for (std::uint32_t c = 0; c < a.bc.component_count(); ++c) {
      const auto hexes = a.bc.component_hexes(c);
      const std::uint32_t image = b.bc.component_of_hex(HexId(r.new_hex_of[hexes[0].value]));
      EXPECT_EQ(b.bc.component_hexes(image).size(), hexes.size());
      for (HexId h : hexes) EXPECT_EQ(b.bc.component_of_hex(HexId(r.new_hex_of[h.value])), image);
    }
  }
}

}  // namespace
}  // namespace hexproof
