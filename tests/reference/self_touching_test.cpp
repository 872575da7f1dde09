// Base-complex components glued to themselves (docs/definitions.md, "Base complex", block
// corners versus distinct corner vertices), on three small meshes whose counts are worked by
// hand in the comments: a handle whose two end faces share a concave boundary edge, the
// genus-2 "double torus" made of two such handles on one hex, and a ring cut once by a patch
// that has the ring on both sides (with, above it, a bent block whose two end faces share an
// interior singular edge).
#include <gtest/gtest.h>

#include "support/bent_block.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generators/sweep.h"
#include "properties/self_touching_properties.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/sheets/sheet_decomposition.h"
#include "support/analysis.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using properties::every_visit_is_a_face;
using properties::sheets_are_fine_sheet_link_classes;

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

// 2D: the hex C = [0,1]^2 and a handle of four quads leaving C through x = 1 and coming back
// through y = 1, around the square hole [1,2]^2; O = (1,1) is a concave boundary vertex of
// C and the handle's two end quads. With `twice`, the same handle turned by 180 degrees about
// C's centre leaves through x = 0 and comes back through y = 0, around (0,0).
QuadSurface handle_quads(bool twice) {
  QuadSurface s;
  auto point = [&](double x, double y) {
    s.points.push_back(x);
    s.points.push_back(y);
    s.points.push_back(0.0);
    return static_cast<std::uint32_t>(s.points.size() / 3 - 1);
  };
  const std::uint32_t a = point(0, 0), b = point(1, 0), o = point(1, 1), d = point(0, 1);
  s.quads.push_back({a, b, o, d});
  auto add_handle = [&](double sign, std::uint32_t c_in, std::uint32_t c_out, std::uint32_t e_in,
                        std::uint32_t e_out) {
    auto p = [&](double x, double y) { return sign > 0 ? point(x, y) : point(1 - x, 1 - y); };
    // Rungs (inner, outer) from the face x = 1 of C to its face y = 1.
    const std::uint32_t i1 = p(2, 1), o1 = p(3, 0), i2 = p(2, 2), o2 = p(3, 3), i3 = p(1, 2), o3 = p(0, 3);
    s.quads.push_back({c_in, c_out, o1, i1});
    s.quads.push_back({i1, o1, o2, i2});
    s.quads.push_back({i2, o2, o3, i3});
    s.quads.push_back({i3, o3, e_out, e_in});
  };
  add_handle(1, o, b, o, d);
  if (twice) add_handle(-1, a, d, a, b);
  return s;
}

HexMesh handle_mesh(bool twice) {
  SweepOptions o;
  o.layers = 1;
  o.direction = {0, 0, 1};
  return sweep(handle_quads(twice), o);
}

// A ring of n sectors, two layers high (radii 1..2, heights 0..2). At angle 0 the upper layer
// leaves room for a wedge hex X standing on the radial edge e at height 1: the edge e is
// interior with valence 5 (two lower, two upper sectors and X). Hexes: lower ring 0..n-1,
// upper sectors n..2n-1, X last.
HexMesh ring_cut_once(int n) {
  HexMesh m;
  const double step = 2 * std::numbers::pi / n, delta = step / 4;
  auto add = [&](double angle, double r, double z) {
    m.add_vertex(r * std::cos(angle), r * std::sin(angle), z);
    return static_cast<std::uint32_t>(m.vertex_count() - 1);
  };
  // grid[k][r][z]: sector boundary k, radius index r, height z (z = 2 at k = 0 is split).
  std::vector<std::array<std::array<std::uint32_t, 3>, 2>> grid(n);
  for (int k = 0; k < n; ++k) {
    for (int r = 0; r < 2; ++r) {
      for (int z = 0; z < 3; ++z) grid[k][r][z] = (k == 0 && z == 2) ? 0 : add(k * step, 1.0 + r, z);
    }
  }
  std::array<std::uint32_t, 2> after, before, apex;  // top at +delta (A side), -delta (B side)
  for (int r = 0; r < 2; ++r) {
    after[r] = add(delta, 1.0 + r, 2);
    before[r] = add(-delta, 1.0 + r, 2);
    apex[r] = add(0, 1.0 + r, 3);
  }
  auto v = [&](int k, int r, int z, bool end) {
    if (k % n == 0 && z == 2) return end ? before[r] : after[r];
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
  m.add_hex({e0, e1, after[1], after[0], before[0], before[1], apex[1], apex[0]});
  return m;
}

std::uint32_t count_self_touching(const BaseComplex& bc) {
  std::uint32_t n = 0;
  for (ComponentId c : bc.components()) n += bc.component(c).self_touching;
  return n;
}

// Every visit is one face, with one corner per block edge of its direction; and the sheets are
// the link classes joined by shared fine dual sheets.
void expect_faces_and_sheets(const Full& x) {
  for (const auto& d : x.duals) {
    EXPECT_TRUE(d->dual().unordered_components.empty()) << "sheet " << d->dual().sheet.value;
    EXPECT_EQ(every_visit_is_a_face(x.a.bc, d->dual()), "") << "sheet " << d->dual().sheet.value;
  }
  const FineDual fine = FineDual::build(x.a.topo);
  EXPECT_EQ(sheets_are_fine_sheet_link_classes(x.a.bc, fine, x.sheets->sheets()), "");
}

const DualSurface& surface_with_face_count(const Full& x, std::size_t faces, std::int64_t euler) {
  for (const auto& d : x.duals) {
    if (d->dual().surface.face_count() == faces && d->dual().surface.euler_characteristic() == euler) return d->dual();
  }
  ADD_FAILURE() << "no dual surface with " << faces << " faces and euler " << euler;
  return x.duals.front()->dual();
}

// One handle: V_B 8 (the 4 vertices of C at both heights), E_B 16 (4 vertical links; per
// height the 4 sides of C, the outer loop of the handle from (1,0) to (0,1) and its inner
// loop from O back to O), F_B 10 (C's bottom, top and two outer sides; the handle's bottom,
// top, outer and inner walls; the two faces between C and the handle), H_B 2: 8 - 16 + 10 - 2 =
// 0, a solid torus. The handle has 8 block corners on 6 distinct vertices (O at both heights
// is a corner of both end faces), its vertical link through O is met by two block edges, and
// its two inner loops are loop links.
TEST(SelfTouching, HandleGluedAlongAConcaveEdge) {
  const Full x = full(handle_mesh(false));
  const BaseComplex& bc = x.a.bc;
  EXPECT_EQ(bc.corner_count(), 8u);
  EXPECT_EQ(bc.link_count(), 16u);
  EXPECT_EQ(bc.patch_count(), 10u);
  ASSERT_EQ(bc.component_count(), 2u);
  const ComponentId handle(bc.component_hexes(ComponentId(0)).size() == 4 ? 0 : 1);
  testing::expect_bent_block(bc, handle);
  const ComponentInfo& c = bc.component(ComponentId(1 - handle.value));
  EXPECT_EQ(c.kind, ComponentKind::kCube);
  EXPECT_FALSE(c.self_touching);
  EXPECT_EQ(c.corners, 8u);
  // Sheets: the mid-height layer (C and the handle), the radial one (C's x and y directions
  // joined by the handle's radial direction: C is crossed twice) and the handle's cross-section.
  EXPECT_EQ(x.sheets->sheets().sheet_count(), 3u);
  // The mid-height layer: C's quad and the handle's quad (O, (1,0), (0,1), O) whose side O-O is
  // the inner wall: 4 vertices, 6 edges, 2 faces, an annulus (Euler 0, two boundary loops).
  const DualSurface& layer = surface_with_face_count(x, 2, 0);
  EXPECT_EQ(layer.surface.vertex_count(), 4u);
  EXPECT_EQ(layer.surface.edge_count(), 6u);
  EXPECT_EQ(layer.surface.boundary_loop_count(), 2u);
  EXPECT_TRUE(layer.unordered_components.empty());
  expect_faces_and_sheets(x);
}

// Two handles: V_B 8, E_B 20 (4 vertical; per height C's 4 sides and per handle an outer link
// and an inner loop), F_B 14 (3 bottom, 3 top, 2 walls per handle, 4 faces around C), H_B 3:
// 8 - 20 + 14 - 3 = -1 = 1 - genus. Both handles are self-touching cubes, C a plain cube. The
// mid-height layer is a disk with two holes: 4 vertices, 8 edges, 3 faces, 3 boundary loops.
TEST(SelfTouching, DoubleTorusHandles) {
  const Full x = full(handle_mesh(true));
  const BaseComplex& bc = x.a.bc;
  EXPECT_EQ(bc.corner_count(), 8u);
  EXPECT_EQ(bc.link_count(), 20u);
  EXPECT_EQ(bc.patch_count(), 14u);
  ASSERT_EQ(bc.component_count(), 3u);
  EXPECT_EQ(count_self_touching(bc), 2u);
  for (ComponentId c : bc.components()) {
    EXPECT_EQ(bc.component(c).kind, ComponentKind::kCube) << bc.component(c).reason;
    EXPECT_EQ(bc.component(c).block_corners, 8u);
    EXPECT_EQ(bc.component(c).corners, bc.component_hexes(c).size() == 1 ? 8u : 6u);
  }
  EXPECT_EQ(x.sheets->sheets().sheet_count(), 4u);
  const DualSurface& layer = surface_with_face_count(x, 3, -1);
  EXPECT_EQ(layer.surface.vertex_count(), 4u);
  EXPECT_EQ(layer.surface.edge_count(), 8u);
  EXPECT_EQ(layer.surface.boundary_loop_count(), 3u);
  expect_faces_and_sheets(x);
}

// The ring cut once (n = 6): V_B 10 (the cut face's 4 vertices, X's 4 upper vertices and its 2
// apex vertices), E_B 21, F_B 14, H_B 3 (lower ring, upper strip, X): 10 - 21 + 14 - 3 = 0.
// The lower ring is a block whose two end faces are the one cut patch: 8 block corners on 4
// vertices, the cut's 4 links met twice, the cut patch met twice, its 4 circles loop links.
// The upper strip is a bent block whose two end faces share the interior edge e (valence 5):
// 8 block corners on 6 vertices, e met twice, and the two circles at height 1 (shared with
// the lower ring) are loop links of it too. X is a plain cube.
TEST(SelfTouching, RingCutOnceAndBlockBentRoundAnInteriorEdge) {
  const int n = 6;
  const Full x = full(ring_cut_once(n));
  const BaseComplex& bc = x.a.bc;
  EXPECT_EQ(bc.corner_count(), 10u);
  EXPECT_EQ(bc.link_count(), 21u);
  EXPECT_EQ(bc.patch_count(), 14u);
  ASSERT_EQ(bc.component_count(), 3u);
  const ComponentId lower = bc.component_of_hex(HexId(0)), upper = bc.component_of_hex(HexId(n)),
                      wedge = bc.component_of_hex(HexId(2 * n));
  const ComponentInfo& r = bc.component(lower);
  EXPECT_EQ(r.kind, ComponentKind::kCube) << r.reason;
  EXPECT_TRUE(r.touches_itself);
  EXPECT_TRUE(r.self_touching);
  EXPECT_EQ(r.block_corners, 8u);
  EXPECT_EQ(r.corners, 4u);
  EXPECT_EQ(bc.identified_corners(lower).size(), 4u);
  EXPECT_EQ(bc.identified_links(lower).size(), 4u);
  EXPECT_EQ(bc.identified_patches(lower).size(), 1u);
  EXPECT_EQ(bc.loop_links(lower).size(), 4u);
  const ComponentInfo& u = bc.component(upper);
  EXPECT_EQ(u.kind, ComponentKind::kCube) << u.reason;
  EXPECT_FALSE(u.touches_itself);
  EXPECT_EQ(u.corners, 6u);
  EXPECT_EQ(bc.identified_links(upper).size(), 1u);
  EXPECT_EQ(bc.identified_corners(upper).size(), 2u);
  EXPECT_EQ(bc.loop_links(upper).size(), 2u);  // its bottom edges: the circles at height 1
  EXPECT_FALSE(bc.component(wedge).self_touching);
  // Sheets: angular (lower and upper cross-sections, a disk), radial (all three: the mid-radius
  // annulus of 5 vertices, 8 edges, 3 faces), the lower ring's mid-height annulus (2 vertices,
  // 3 edges: a quad with both its vertices repeated), and the upper vertical one (X twice).
  EXPECT_EQ(x.sheets->sheets().sheet_count(), 4u);
  const DualSurface& radial = surface_with_face_count(x, 3, 0);
  EXPECT_EQ(radial.surface.vertex_count(), 5u);
  EXPECT_EQ(radial.surface.edge_count(), 8u);
  const DualSurface& mid = surface_with_face_count(x, 1, 0);
  EXPECT_EQ(mid.surface.vertex_count(), 2u);
  EXPECT_EQ(mid.surface.edge_count(), 3u);
  EXPECT_EQ(mid.surface.face_vertices(0).size(), 4u);
  expect_faces_and_sheets(x);
}

}  // namespace
}  // namespace hexproof
