#include "reference/dual_surface/dual_surface_analysis.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <type_traits>

#include "generators/grid.h"
#include "generators/octree.h"
#include "generators/pillow.h"
#include "generators/revolve.h"
#include "properties/dual_surface_properties.h"
#include "support/analysis.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using Built = testing::Analysis;

struct Multi {
  Built b;
  std::unique_ptr<SheetDecomposition> sheets;
  std::vector<std::unique_ptr<DualSurfaceAnalysis>> duals;
};

Multi multi(HexMesh m) {
  Multi x{testing::analyse(std::move(m)), nullptr, {}};
  x.sheets = std::make_unique<SheetDecomposition>(x.b.bc, MetricProfile::kPaper);
  x.duals = analyse_dual_surfaces(x.b.mesh, x.b.topo, x.b.bc, *x.sheets);
  return x;
}

void expect_properties(const Multi& x) {
  for (const auto& a : x.duals) {
    EXPECT_EQ(properties::dual_faces_match_visits(x.sheets->sheets(), a->dual()), "");
    EXPECT_EQ(properties::dual_crossings_match_intersections(x.sheets->sheets(), a->dual()), "");
    EXPECT_EQ(properties::dual_boundary_matches_sheet(x.b.topo, x.b.bc, x.sheets->sheets(), a->dual()), "");
    EXPECT_EQ(properties::dual_euler_consistent(a->dual()), "");
    EXPECT_EQ(properties::quad_valences_match_euler(a->dual().surface), "");
    EXPECT_EQ(properties::chords_cover_quad_slots(*a), "");
  }
}

Point3 vertex(const PolygonSurface& s, std::uint32_t v) {
  return {s.points()[3 * v], s.points()[3 * v + 1], s.points()[3 * v + 2]};
}

// Box 3 x 3 x 2 (unit spacing): each of the 3 sheets is the single block visited once, so its
// dual surface is one quad through the midpoints of the 4 parallel box edges. Its 4 vertices
// are boundary vertices of valence 1 (singular, corners), its 4 sides are the 2D links, and the
// block is the only 2D component: 2 chords that intersect there (I = 1, p = 0, m = 1). Paper
// diagonal c = mean(1) + 0 + 1 = 2, so ||M||_F = sqrt(4 + 4 + 1 + 1). One chord covers the
// component; its 1 x 1 matrix is c = 0 + 0 + 1: complexity 1.
TEST(DualSurface, BoxSheetsAreSingleQuads) {
  const Multi x = multi(make_grid(3, 3, 2));
  ASSERT_EQ(x.duals.size(), 3u);
  for (const auto& a : x.duals) {
    const PolygonSurface& s = a->dual().surface;
    EXPECT_EQ(s.face_count(), 1u);
    EXPECT_EQ(s.vertex_count(), 4u);
    EXPECT_EQ(s.edge_count(), 4u);
    EXPECT_EQ(s.boundary_edge_count(), 4u);
    EXPECT_EQ(s.euler_characteristic(), 1);
    EXPECT_EQ(s.boundary_loop_count(), 1u);
    EXPECT_TRUE(s.orientable());
    EXPECT_EQ(a->dual().crossings, 0u);
    EXPECT_EQ(a->complex().singular_vertex_count(), 4u);
    EXPECT_EQ(a->complex().corner_count(), 4u);
    EXPECT_EQ(a->complex().link_count(), 4u);
    EXPECT_EQ(a->complex().component_count(), 1u);
    ASSERT_EQ(a->chords().sheets().sheet_count(), 2u);
    ASSERT_EQ(a->chords().relations().list().size(), 1u);
    EXPECT_EQ(a->chords().relations().list()[0].kind, RelationKind::kIntersecting);
    EXPECT_DOUBLE_EQ(a->chords().main().all_metrics.frobenius, std::sqrt(10.0));
    EXPECT_EQ(raw_ids(a->chords().main().main), (std::vector<std::uint32_t>{0}));
    EXPECT_DOUBLE_EQ(a->complexity(), 1.0);
    EXPECT_EQ(a->skeletons().line_chord, (std::vector<std::uint32_t>{0, 1}));
  }
  // The sheet of the vertical box edges (x = 0 or 3, y = 0 or 3) lies at mid height z = 1.
  bool found_vertical = false;
  for (const auto& a : x.duals) {
    const PolygonSurface& s = a->dual().surface;
    bool all_mid = true;
    for (std::uint32_t v = 0; v < 4; ++v) {
      const Point3 p = vertex(s, v);
      all_mid &= p.z == 1.0 && (p.x == 0 || p.x == 3) && (p.y == 0 || p.y == 3);
    }
    found_vertical |= all_mid;
    if (!all_mid) continue;
    // Its chord skeletons cross the square through the midpoints of opposite sides.
    const ChordSkeletons& k = a->skeletons();
    for (std::uint32_t line = 0; line < 2; ++line) {
      ASSERT_EQ(k.lines[line].size(), 2u);
      const std::uint32_t p0 = k.lines[line][0], p1 = k.lines[line][1];
      const double mx = (k.points[3 * p0] + k.points[3 * p1]) / 2,
                   my = (k.points[3 * p0 + 1] + k.points[3 * p1 + 1]) / 2;
      EXPECT_DOUBLE_EQ(mx, 1.5);
      EXPECT_DOUBLE_EQ(my, 1.5);
    }
  }
  EXPECT_TRUE(found_vertical);
  expect_properties(x);
}

// The same box, read through the typed ids: the quad's face lies in base-complex component 0,
// its vertices sit on the sheet's four links (increasing), and each of its 2D links has the one
// 2D component on one side and nothing (CellComplexView::kOutside) on the other.
TEST(DualSurface, BoxSheetIdsNameTheirSpaces) {
  const Multi x = multi(make_grid(3, 3, 2));
  static_assert(std::is_same_v<decltype(x.duals[0]->dual().vertex_link)::value_type, LinkId>);
  static_assert(std::is_same_v<decltype(x.duals[0]->dual().face_component)::value_type, ComponentId>);
  static_assert(std::is_same_v<decltype(x.duals[0]->complex().link_components(QuadLinkId(0)))::value_type,
                               QuadComponentId>);
  for (const auto& a : x.duals) {
    const DualSurface& d = a->dual();
    EXPECT_EQ(d.face_component, (std::vector<ComponentId>{ComponentId(0)}));
    const auto links = x.sheets->sheets().links(d.sheet);
    EXPECT_EQ(d.vertex_link, (std::vector<LinkId>(links.begin(), links.end())));
    EXPECT_EQ(d.vertex_link.size(), 4u);
    for (QuadLinkId l : a->complex().links()) {
      const auto sides = a->complex().link_components(l);
      EXPECT_EQ(sides[0], QuadComponentId(0));
      EXPECT_EQ(sides[1].value, detail::CellComplexView::kOutside);
    }
  }
}

// Ring: the single sheet's parallel links are the 4 closed loops, so its dual surface is one
// quad; each closed link is represented by its vertex nearest the first hex of the ring (ties
// to the first in walking order), so the quad is a meridian cross-section: all four vertices
// at one angle about the ring's axis.
TEST(DualSurface, RingSheetIsAMeridianQuad) {
  const Multi x = multi(testing::hex_ring(6));
  ASSERT_EQ(x.duals.size(), 1u);
  const PolygonSurface& s = x.duals[0]->dual().surface;
  ASSERT_EQ(s.face_count(), 1u);
  ASSERT_EQ(s.vertex_count(), 4u);
  const double angle = std::atan2(vertex(s, 0).y, vertex(s, 0).x);
  for (std::uint32_t v = 1; v < 4; ++v) EXPECT_NEAR(std::atan2(vertex(s, v).y, vertex(s, v).x), angle, 1e-12);
  EXPECT_EQ(s.boundary_edge_count(), 4u);
  expect_properties(x);
}

// Self-intersecting sheet (see SheetDecomposition.QuarterTurnRingWithPillowHasA2Intersection):
// the sheet with I2 = 4 crosses itself in 4 components, so its dual surface has 4 crossing
// segments, counted as non-manifold edges; its faces still equal its visits.
TEST(DualSurface, SelfIntersectingSheetHasNonManifoldEdges) {
  const HexMesh ring = revolve_square(1, 12, 1);
  std::vector<std::uint8_t> shrink(ring.hex_count(), 0);
  shrink[0] = 1;
  const Multi x = multi(pillow(ring, shrink));
  std::size_t crossing_sheets = 0;
  for (const auto& a : x.duals) {
    const SheetId s = a->dual().sheet;
    if (x.sheets->sheets().simple(s)) {
      EXPECT_EQ(a->dual().non_manifold_edges(), 0u);
      continue;
    }
    ++crossing_sheets;
    EXPECT_EQ(a->dual().crossings, x.sheets->sheets().i2(s));
    EXPECT_EQ(a->dual().crossings, 4u);
    EXPECT_GE(a->dual().non_manifold_edges(), 4u);
  }
  EXPECT_EQ(crossing_sheets, 1u);
  expect_properties(x);
}

// Padding a box: the pillow sheet is closed (a sphere): no boundary, chi = 2, and the valence
// defects of its quads sum to 8.
TEST(DualSurface, PaddingSheetIsAClosedSphere) {
  const Multi x = multi(pad(make_grid(2, 2, 2)));
  std::size_t closed = 0;
  for (const auto& a : x.duals) {
    const PolygonSurface& s = a->dual().surface;
    if (s.boundary_edge_count() != 0) continue;
    ++closed;
    EXPECT_EQ(s.euler_characteristic(), 2);
    EXPECT_EQ(s.piece_count(), 1u);
    EXPECT_TRUE(s.orientable());
    EXPECT_GT(a->complex().singular_vertex_count(), 0u);
  }
  EXPECT_EQ(closed, 1u);
  expect_properties(x);
}

// Revolving with two quarter turns makes each cross-section sheet a Moebius band: its dual
// surface is non-orientable (needs a pillow so that the ring has base-complex links).
TEST(DualSurface, HalfTurnRingGivesANonOrientableSurface) {
  const HexMesh ring = revolve_square(1, 12, 2);
  std::vector<std::uint8_t> shrink(ring.hex_count(), 0);
  shrink[0] = 1;
  const Multi x = multi(pillow(ring, shrink));
  std::size_t non_orientable = 0;
  for (const auto& a : x.duals) non_orientable += !a->dual().surface.orientable();
  EXPECT_GT(non_orientable, 0u);
  expect_properties(x);
}

// Regression (found by the catalogue on the recipe "revolve m 1 steps 3 quarter-turns 1"): a
// one-hex cross-section with a quarter turn joins the four corner loops into one closed link,
// so the ring block's visit has a single parallel link and no face. The visit is listed as
// unordered, the surface is one isolated vertex, and the Euler properties do not apply to it
// (they used to report chi = 1 > 2 * 0 pieces - 0 loops).
TEST(DualSurface, RingWithOneLoopLinkHasAnUnorderedVisit) {
  const Multi x = multi(revolve_square(1, 3, 1));
  ASSERT_EQ(x.duals.size(), 1u);
  const DualSurface& d = x.duals[0]->dual();
  EXPECT_EQ(d.surface.face_count(), 0u);
  EXPECT_EQ(d.surface.vertex_count(), 1u);
  EXPECT_EQ(d.unordered_components, (std::vector<ComponentId>{ComponentId(0)}));
  expect_properties(x);
}

// The surfaces are built in parallel, largest first: each lands in its sheet's slot, and one
// thread or two give the same surfaces, complexes, chords and skeletons (an octree mesh, with
// sheets of very different sizes).
TEST(DualSurface, SameSurfacesOnOneAndTwoThreads) {
  OctreeBox box;
  box.cells = {2, 2, 2};
  auto refine = [](const std::array<double, 3>& lo, const std::array<double, 3>&, std::uint32_t level) {
    return level == 0 ? lo[0] < 1 : lo[0] < 0.5 && lo[1] < 0.5;
  };
  const Built b = testing::analyse(octree_mesh(box, 2, refine).mesh);
  const SheetDecomposition sheets(b.bc, MetricProfile::kPaper);
  ASSERT_GT(sheets.sheets().sheet_count(), 3u);
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return analyse_dual_surfaces(b.mesh, b.topo, b.bc, sheets);
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.size(), sheets.sheets().sheet_count());
  ASSERT_EQ(two.size(), one.size());
  std::size_t faces = 0;
  for (std::size_t s = 0; s < one.size(); ++s) {
    const DualSurfaceAnalysis &a = *one[s], &c = *two[s];
    EXPECT_EQ(a.dual().sheet, SheetId(static_cast<std::uint32_t>(s)));
    EXPECT_EQ(c.dual().sheet, a.dual().sheet);
    const PolygonSurface &p = a.dual().surface, &q = c.dual().surface;
    faces += p.face_count();
    EXPECT_EQ(std::vector<double>(p.points().begin(), p.points().end()),
              std::vector<double>(q.points().begin(), q.points().end()));
    EXPECT_EQ(p.faces().items, q.faces().items);
    EXPECT_EQ(p.faces().offsets, q.faces().offsets);
    EXPECT_EQ(p.edge_count(), q.edge_count());
    EXPECT_EQ(a.complex().link_count(), c.complex().link_count());
    EXPECT_EQ(a.chords().sheets().sheet_count(), c.chords().sheets().sheet_count());
    EXPECT_EQ(raw_ids(a.chords().main().main), raw_ids(c.chords().main().main));
    EXPECT_EQ(a.skeletons().points, c.skeletons().points);
    EXPECT_EQ(a.skeletons().lines.items, c.skeletons().lines.items);
    EXPECT_EQ(a.skeletons().line_chord, c.skeletons().line_chord);
  }
  EXPECT_GT(faces, one.size());
}

}  // namespace
}  // namespace hexproof
