// A ring pinched to one interior edge of valence 6 (issue 16, part 1): two bent blocks whose
// two end faces share that edge, each closed by a wedge hex. Counts worked by hand below;
// definitions in docs/definitions.md ("Singularities", "Base complex": block corners versus
// distinct corner vertices, self-touching, loop links).
#include <gtest/gtest.h>

#include "support/bent_block.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "properties/self_touching_properties.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/sheets/sheet_decomposition.h"
#include "support/analysis.h"
#include "validators/geometric_checks.h"

using namespace hexproof::validators;

namespace hexproof {
namespace {

using properties::every_visit_is_a_face;
using properties::sheets_are_fine_sheet_link_classes;

// A ring of n sectors, two layers high (radii 1..2, heights 0..2). At angle 0 both layers are
// pinched to the radial edge e at height 1: the top of the upper layer is split into the edges
// a (angle +delta) and b (-delta) at height 2, and the wedge hex X fills the gap between them
// with its ridge at height 3; the bottom of the lower layer likewise (a', b' at height 0, the
// wedge Y with its ridge at height -1). Around e: upper 0, X, upper n-1, lower n-1, Y, lower 0.
// Hexes: lower sectors 0..n-1, upper sectors n..2n-1, X = 2n, Y = 2n + 1.
HexMesh ring_pinched_to_an_edge(int n) {
  HexMesh m;
  const double step = 2 * std::numbers::pi / n, delta = step / 4;
  auto add = [&](double angle, double r, double z) {
    m.add_vertex(r * std::cos(angle), r * std::sin(angle), z);
    return static_cast<std::uint32_t>(m.vertex_count() - 1);
  };
  // grid[k][r][z]: sector boundary k, radius index r, height z; at k = 0 only z = 1 exists.
  std::vector<std::array<std::array<std::uint32_t, 3>, 2>> grid(n);
  for (int k = 0; k < n; ++k) {
    for (int r = 0; r < 2; ++r) {
      for (int z = 0; z < 3; ++z) grid[k][r][z] = (k == 0 && z != 1) ? 0 : add(k * step, 1.0 + r, z);
    }
  }
  // Per radius: [0] split top after/before, apex; [1] split bottom after/before, apex.
  std::array<std::array<std::uint32_t, 2>, 2> after, before, apex;
  for (int side = 0; side < 2; ++side) {
    const double z = side == 0 ? 2 : 0, tip = side == 0 ? 3 : -1;
    for (int r = 0; r < 2; ++r) {
      after[side][r] = add(delta, 1.0 + r, z);
      before[side][r] = add(-delta, 1.0 + r, z);
      apex[side][r] = add(0, 1.0 + r, tip);
    }
  }
  auto v = [&](int k, int r, int z, bool end) {
    if (k % n == 0 && z != 1) return end ? before[z == 0][r] : after[z == 0][r];
    return grid[k % n][r][z];
  };
  for (int layer = 0; layer < 2; ++layer) {
    for (int k = 0; k < n; ++k) {
      const int z0 = layer, z1 = layer + 1;
      m.add_hex({v(k, 0, z0, false), v(k, 1, z0, false), v(k + 1, 1, z0, true), v(k + 1, 0, z0, true),
                 v(k, 0, z1, false), v(k, 1, z1, false), v(k + 1, 1, z1, true), v(k + 1, 0, z1, true)});
    }
  }
  const std::uint32_t e0 = grid[0][0][1], e1 = grid[0][1][1];
  m.add_hex({e0, e1, after[0][1], after[0][0], before[0][0], before[0][1], apex[0][1], apex[0][0]});
  // Y is X mirrored in z with a and b swapped (two reflections: positively oriented again).
  m.add_hex({e0, e1, before[1][1], before[1][0], after[1][0], after[1][1], apex[1][1], apex[1][0]});
  return m;
}

struct Full {
  testing::Analysis a;
  std::unique_ptr<SheetDecomposition> sheets;
  std::vector<std::unique_ptr<DualSurfaceAnalysis>> duals;
};

Full full(HexMesh m) {
  Full x{testing::analyse(std::move(m)), nullptr, {}};
  x.sheets = std::make_unique<SheetDecomposition>(x.a.bc, MetricProfile::kPaper);
  x.duals = analyse_dual_surfaces(x.a.mesh, x.a.topo, x.a.bc, *x.sheets);
  return x;
}

std::uint32_t curves_of_valence(const SingularityGraph& s, std::uint32_t valence) {
  std::uint32_t n = 0;
  for (CurveId c : s.curves()) n += s.curve(c).valence == valence;
  return n;
}

// Singularities. Interior edges are the radial edges at height 1; those at angle k != 0 have
// valence 4, e has 6. Boundary edges of valence 1: per ridge side (top, bottom) and radius,
// the circle from a to b (n edges) and the two wedge edges b-apex, apex-a, a loop of n + 2
// edges through the apex (3 irregular edges there); plus the ridge apex0-apex1. Every other
// boundary edge lies in 2 hexes. So 1 + 2 (2 (n + 2) + 1) = 4n + 11 irregular edges, singular
// vertices e0, e1 (one irregular edge each) and the 4 apexes, and 7 curves: e (valence 6),
// 4 valence-1 loops through an apex and 2 ridges.
//
// Base complex. Separation faces: the 4 faces between the wedges and the sectors (their other
// edges are on the boundary) and the whole annulus at height 1, traced across the regular
// radial edges from both sides of e. Complex edges: the irregular ones, the circles at height 1
// on both walls (loop links through e0, e1: 3 complex faces on a boundary edge), the 8 wall
// edges e-a, e-b, e-a', e-b' and the 4 edges a0-a1, b0-b1, a'0-a'1, b'0-b'1.
// V_B 14: the 6 singular vertices and the 8 vertices of a, b, a', b' (4 complex edges each).
// E_B 29: e; per wedge 7 (the ridge and, per radius, the valence-1 loop cut by the corners a
// and b into apex-a, the circle a..b and b-apex); 2 circles at height 1; 8 wall edges; the 4
// edges a, b, a', b'.
// F_B 19: per layer the roof strip and the two wall strips (6), per wedge two roofs and two
// walls (8), the 4 wedge/sector faces, and the annulus at height 1. H_B 4: lower strip, upper
// strip, X, Y. 14 - 29 + 19 - 4 = 0: two solid tori glued along an annulus, a solid torus.
//
// Each strip is a bent block: 8 block corners on 6 distinct vertices (e0 and e1 are corners of
// both end faces), 12 block edges on 11 links (e is both end faces' inner edge), its 6 block
// faces on 6 patches, its two circles at height 1 loop links; it does not touch itself (the
// annulus has the other strip on its far side). The wedges are plain cubes.
struct HandCounts {
  std::size_t irregular_edges, singular_vertices, curves, corners, links, patches, components;
};

HandCounts hand_counts(int n) { return {4u * n + 11, 6, 7, 14, 29, 19, 4}; }

void expect_hand_counts(int n) {
  SCOPED_TRACE("n = " + std::to_string(n));
  const testing::Analysis a = testing::analyse(ring_pinched_to_an_edge(n));
  const HandCounts h = hand_counts(n);
  std::size_t irregular = 0, singular = 0;
  for (EdgeId e : a.sing.edges()) irregular += a.sing.edge_irregular(e);
  for (VertexId v : a.sing.vertices()) singular += a.sing.vertex_singular(v);
  EXPECT_EQ(irregular, h.irregular_edges);
  EXPECT_EQ(singular, h.singular_vertices);
  EXPECT_EQ(a.sing.curve_count(), h.curves);
  EXPECT_EQ(curves_of_valence(a.sing, 6), 1u);
  EXPECT_EQ(curves_of_valence(a.sing, 1), 6u);
  EXPECT_EQ(a.bc.corner_count(), h.corners);
  EXPECT_EQ(a.bc.link_count(), h.links);
  EXPECT_EQ(a.bc.patch_count(), h.patches);
  EXPECT_EQ(a.bc.component_count(), h.components);
}

// The fixture is a valid mesh: every hex untangled (the wedges' ridges stand clear of the
// sectors' roofs), for every n used below.
TEST(Valence6, RingPinchedToAnEdgeIsUntangled) {
  for (int n : {3, 4, 6, 9}) {
    const HexMesh m = ring_pinched_to_an_edge(n);
    for (HexId h : m.hexes()) {
      const HexGeometry g = hex_geometry(hex_points(m, h));
      EXPECT_FALSE(g.inverted() || g.degenerate()) << "n = " << n << ", hex " << h.value;
      EXPECT_GT(g.scaled_jacobian, 0.0) << "n = " << n << ", hex " << h.value;
    }
  }
}

TEST(Valence6, CountsOfTheRingPinchedToAnEdge) {
  for (int n : {3, 4, 6, 9}) expect_hand_counts(n);
}

// The valence-6 edge e: interior, 6 hexes, one curve from e0 to e1.
EdgeId pinch_edge(const testing::Analysis& a) {
  const std::uint32_t e0 = 0, e1 = 1;  // grid[0][0][1], grid[0][1][1]: the first two vertices
  for (CurveId c : a.sing.curves()) {
    if (a.sing.curve(c).valence != 6) continue;
    const auto edges = a.sing.curve_edges(c);
    EXPECT_EQ(edges.size(), 1u);
    EXPECT_FALSE(a.sing.curve(c).on_boundary);
    EXPECT_EQ(std::min(a.sing.curve(c).front.value, a.sing.curve(c).back.value), e0);
    EXPECT_EQ(std::max(a.sing.curve(c).front.value, a.sing.curve(c).back.value), e1);
    return edges.front();
  }
  ADD_FAILURE() << "no valence-6 curve";
  return EdgeId(0);
}

const DualSurface* surface_with(const Full& x, std::size_t faces, std::int64_t euler, std::size_t vertices) {
  for (const auto& d : x.duals) {
    const PolygonSurface& s = d->dual().surface;
    if (s.face_count() == faces && s.euler_characteristic() == euler && s.vertex_count() == vertices) return &d->dual();
  }
  return nullptr;
}

// Sheets (classes of parallel links): radial (e joins both strips' radial links with both
// wedges' ridge direction: 4 visits), angular (the two strips' circles: 2 visits), and per
// layer the vertical one, which crosses its wedge twice (the wedge edges a-apex and b-apex are
// parallel in X to the sector edges e-b and e-a): 3 visits. 4 sheets, 12 visits = 3 per block.
// Dual surfaces (vertex per link, face per visit): radial V 7 (e, a, b, a', b' and the two
// ridges), E 11 (the annulus gives the loop edge e-e), F 4, an annulus; angular V 6 (the six
// circles), E 7, F 2, a disk; each vertical V 8, E 10, F 3, a disk with one boundary loop.
TEST(Valence6, BentBlocksSharingAnInteriorValenceSixEdge) {
  const int n = 6;
  const Full x = full(ring_pinched_to_an_edge(n));
  const BaseComplex& bc = x.a.bc;
  const EdgeId e = pinch_edge(x.a);
  EXPECT_EQ(x.a.topo.edge_valence(e), 6u);
  EXPECT_TRUE(bc.edge_in_complex(e));
  ASSERT_EQ(bc.component_count(), 4u);
  const ComponentId lower = bc.component_of_hex(HexId(0)), upper = bc.component_of_hex(HexId(n));
  const ComponentId wedge_x = bc.component_of_hex(HexId(2 * n)), wedge_y = bc.component_of_hex(HexId(2 * n + 1));
  EXPECT_EQ(bc.component_hexes(lower).size(), static_cast<std::size_t>(n));
  EXPECT_EQ(bc.component_hexes(upper).size(), static_cast<std::size_t>(n));
  testing::expect_bent_block(bc, lower);
  testing::expect_bent_block(bc, upper);
  for (ComponentId w : {wedge_x, wedge_y}) {
    EXPECT_EQ(bc.component(w).kind, ComponentKind::kCube) << bc.component(w).reason;
    EXPECT_FALSE(bc.component(w).self_touching);
    EXPECT_EQ(bc.component(w).corners, 8u);
    EXPECT_EQ(bc.component(w).block_corners, 8u);
    EXPECT_EQ(bc.component_links(w).size(), 12u);
  }
  EXPECT_EQ(x.sheets->sheets().sheet_count(), 4u);
  ASSERT_EQ(x.duals.size(), 4u);
  const DualSurface* radial = surface_with(x, 4, 0, 7);
  ASSERT_NE(radial, nullptr);
  EXPECT_EQ(radial->surface.edge_count(), 11u);
  EXPECT_EQ(radial->surface.boundary_loop_count(), 2u);
  const DualSurface* angular = surface_with(x, 2, 1, 6);
  ASSERT_NE(angular, nullptr);
  EXPECT_EQ(angular->surface.edge_count(), 7u);
  EXPECT_EQ(angular->surface.boundary_loop_count(), 1u);
  std::size_t vertical = 0;
  for (const auto& d : x.duals) {
    const PolygonSurface& s = d->dual().surface;
    if (s.face_count() != 3) continue;
    ++vertical;
    EXPECT_EQ(s.vertex_count(), 8u);
    EXPECT_EQ(s.edge_count(), 10u);
    EXPECT_EQ(s.boundary_loop_count(), 1u);
  }
  EXPECT_EQ(vertical, 2u);
  for (const auto& d : x.duals) {
    EXPECT_TRUE(d->dual().unordered_components.empty()) << "sheet " << d->dual().sheet.value;
    EXPECT_EQ(every_visit_is_a_face(bc, d->dual()), "") << "sheet " << d->dual().sheet.value;
  }
  const FineDual fine = FineDual::build(x.a.topo);
  EXPECT_EQ(sheets_are_fine_sheet_link_classes(bc, fine, x.sheets->sheets()), "");
}

}  // namespace
}  // namespace hexproof
