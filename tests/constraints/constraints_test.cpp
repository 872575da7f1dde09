// [SJ08] constraints on meshes worked by hand: box grids, a partial pillow under one face,
// polycubes with and without padding, warped, bent, tapered and graded grids, doublets.
#include "reference/constraints/constraints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "constraints/structured_mesh.h"
#include "generators/grid.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

struct Measured : testing::StructuredMesh {
  ConstraintReport r;
};

std::unique_ptr<Measured> measure(HexMesh m, const ConstraintOptions& options = {}) {
  auto out = testing::structured<Measured>(std::move(m));
  out->r = measure_constraints(out->mesh, out->topo, out->dual, options);
  return out;
}

double deg(double radians) { return radians * 180.0 / std::numbers::pi; }
double angle_between(std::array<double, 3> a, std::array<double, 3> b) {
  const double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return deg(
      std::acos(d / std::sqrt((a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]))));
}

// A box: six faces, twelve edges, eight corners; each face lies on one layer of hexes (one
// sheet), each box edge on the corner column (one chord), each corner in one hex with three
// curves. Every sheet is planar with cubes: 90 degrees, no curvature, ratios 1.
TEST(Constraints, BoxGridSixSurfacesOneSheetEachAllSatisfied) {
  const auto m = measure(make_grid(3, 4, 5));
  const ConstraintReport& r = m->r;
  EXPECT_EQ(r.features.surface_count, 6u);
  EXPECT_EQ(r.features.curves.chains.size(), 12u);
  EXPECT_EQ(r.features.vertices.size(), 8u);
  EXPECT_EQ(r.surfaces_multi_sheet(), 0u);
  EXPECT_TRUE(r.boundary_satisfied());
  // The bottom face (z = 0) is captured by the bottom layer: hex 0's z slot.
  const FaceId bottom = m->topo.hex_face(HexId(0), 4);
  const std::uint32_t s = r.features.surface_of_face[bottom.value];
  EXPECT_EQ(r.surfaces[s].sheets, std::vector<std::uint32_t>{m->dual.sheet_of_slot(HexId(0), 2)});
  EXPECT_EQ(r.surfaces[s].faces, 3u * 4);
  EXPECT_EQ(r.surfaces[s].patches, 1u);
  EXPECT_TRUE(r.surfaces[s].transition_hexes.empty());
  std::vector<std::size_t> curve_lengths;
  for (std::size_t c = 0; c < r.curves.size(); ++c) {
    EXPECT_EQ(r.curves[c].chords.size(), 1u);
    EXPECT_TRUE(r.curves[c].consecutive);
    EXPECT_EQ(r.curves[c].uncaptured_edges, 0u);
    curve_lengths.push_back(r.features.curves.edges[c].size());
  }
  std::sort(curve_lengths.begin(), curve_lengths.end());
  EXPECT_EQ(curve_lengths, (std::vector<std::size_t>{3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5}));
  for (const VertexCapture& v : r.vertices) {
    EXPECT_EQ(v.curves, 3u);
    EXPECT_EQ(v.centroids, 1u);
    EXPECT_EQ(v.sheet_triples, 1u);
    EXPECT_EQ(v.needed, 1u);
    EXPECT_TRUE(v.node);
  }
  ASSERT_EQ(r.sheets.size(), 3u + 4 + 5);
  for (const SheetQuality& q : r.sheets) {
    EXPECT_DOUBLE_EQ(q.orthogonality.min, 90.0);
    EXPECT_DOUBLE_EQ(q.curvature.max, 0.0);
    EXPECT_GT(q.curvature.count, 0u);
    EXPECT_DOUBLE_EQ(q.keystone.min, 1.0);
    EXPECT_DOUBLE_EQ(q.density.min, 1.0);
    EXPECT_EQ(q.regular_edges, q.edges);  // box edges have valence 1 = ideal for 90 degrees
  }
  EXPECT_TRUE(r.hex_doublets.empty());
  EXPECT_TRUE(r.face_doublets.empty());
  EXPECT_TRUE(r.near_doublets.empty());
}

// A gentler feature angle than the box's 90 degrees changes nothing; one above it finds no
// feature at all: one closed surface, no curve, no vertex.
TEST(Constraints, AngleThresholdDecidesWhatIsAFeature) {
  ConstraintOptions o;
  o.features.angle_deg = 95;
  const auto m = measure(make_grid(2, 2, 2), o);
  EXPECT_EQ(m->r.features.surface_count, 1u);
  EXPECT_EQ(m->r.features.curves.chains.size(), 0u);
  EXPECT_EQ(m->r.features.vertices.size(), 0u);
  // One surface, captured by the six outer layers.
  EXPECT_EQ(m->r.surfaces[0].sheets.size(), 6u);
  EXPECT_EQ(m->r.surfaces[0].patches, 6u);
}

// A 4x4x4 grid with the 2x2x1 block of hexes (1..2, 1..2, 3) under the top face pillowed,
// its top quads included. The top face is then captured by the padding sheet over the block
// and by the top layer elsewhere: two sheets, two patches. The transition hexes are the four
// new hexes under the block's top quads and the eight top-layer hexes sharing a boundary edge
// with them (two per side of the block; the four diagonal neighbours share only a vertex).
TEST(Constraints, PartialPillowUnderTopFaceCapturesItWithTwoSheets) {
  const HexMesh grid = make_grid(4, 4, 4);
  std::vector<std::uint8_t> shrink(grid.hex_count(), 0);
  auto id = [](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return i + 4 * (j + 4 * k); };
  for (std::uint32_t i = 1; i <= 2; ++i) {
    for (std::uint32_t j = 1; j <= 2; ++j) shrink[id(i, j, 3)] = 1;
  }
  const auto m = measure(pillow(grid, shrink));
  const ConstraintReport& r = m->r;
  EXPECT_EQ(r.features.surface_count, 6u);  // the boundary geometry did not change
  EXPECT_EQ(r.features.curves.chains.size(), 12u);
  EXPECT_EQ(r.features.vertices.size(), 8u);
  ASSERT_EQ(r.surfaces_multi_sheet(), 1u);
  const std::uint32_t top = r.features.surface_of_face[m->topo.hex_face(HexId(id(0, 0, 3)), 5).value];
  const SurfaceCapture& t = r.surfaces[top];
  ASSERT_EQ(t.sheets.size(), 2u);
  const std::uint32_t top_layer = m->dual.sheet_of_slot(HexId(id(0, 0, 3)), 2);
  EXPECT_TRUE(std::find(t.sheets.begin(), t.sheets.end(), top_layer) != t.sheets.end());
  EXPECT_EQ(t.patches, 2u);
  EXPECT_FALSE(t.satisfied());
  std::vector<std::uint32_t> old_hexes, new_hexes;
  for (HexId h : t.transition_hexes) (h.value < 64 ? old_hexes : new_hexes).push_back(h.value);
  EXPECT_EQ(old_hexes, (std::vector<std::uint32_t>{id(1, 0, 3), id(2, 0, 3), id(0, 1, 3), id(3, 1, 3), id(0, 2, 3),
                                                   id(3, 2, 3), id(1, 3, 3), id(2, 3, 3)}));
  ASSERT_EQ(new_hexes.size(), 4u);
  for (std::uint32_t h : new_hexes) {
    // A new hex with a top quad on the top surface, captured by the other sheet.
    bool on_top = false;
    for (int f = 0; f < 6; ++f) {
      const FaceId face = m->topo.hex_face(HexId(h), f);
      if (m->topo.face_on_boundary(face) && r.features.surface_of_face[face.value] == top) {
        on_top = true;
        EXPECT_NE(capturing_sheet(m->topo, m->dual, face), top_layer);
      }
    }
    EXPECT_TRUE(on_top) << h;
  }
  // The other five faces and every curve and corner are untouched.
  EXPECT_EQ(r.surfaces_satisfied(), 5u);
  EXPECT_EQ(r.curves_satisfied(), 12u);
  EXPECT_EQ(r.vertices_satisfied(), 8u);
  // The pillow raises the valence of the boundary edges round the block to 3 on a flat face:
  // the sheets through them are no longer fully regular.
  std::uint32_t irregular_sheets = 0;
  for (const SheetQuality& q : r.sheets) irregular_sheets += q.regular_edges < q.edges;
  EXPECT_GT(irregular_sheets, 0u);
}

// An L of three unit voxels split 2x2x2: 8 surfaces (top, bottom, six walls), 18 curves
// (6 + 6 outline edges and 6 vertical ones, one concave), 12 vertices. Unpadded, the concave
// edge (valence 3) is followed by the chord of its middle hex and everything is satisfied.
// Padded, the one padding sheet captures all eight surfaces, and no curve lies on two
// different capturing sheets any more: every curve edge is uncaptured.
TEST(Constraints, PolycubeWithoutAndWithPadding) {
  const HexMesh l = make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2);
  const auto plain = measure(l);
  const auto padded = measure(pad(l));
  for (const auto* m : {plain.get(), padded.get()}) {
    EXPECT_EQ(m->r.features.surface_count, 8u);
    EXPECT_EQ(m->r.features.curves.chains.size(), 18u);
    EXPECT_EQ(m->r.features.vertices.size(), 12u);
    EXPECT_EQ(m->r.surfaces_satisfied(), 8u);
  }
  EXPECT_TRUE(plain->r.boundary_satisfied());
  for (const SheetQuality& q : plain->r.sheets) EXPECT_EQ(q.regular_edges, q.edges);

  const std::uint32_t pad_sheet = padded->r.surfaces[0].sheets[0];
  for (const SurfaceCapture& s : padded->r.surfaces) EXPECT_EQ(s.sheets, std::vector<std::uint32_t>{pad_sheet});
  EXPECT_EQ(padded->r.curves_satisfied(), 0u);
  for (std::size_t c = 0; c < padded->r.curves.size(); ++c) {
    EXPECT_EQ(padded->r.curves[c].uncaptured_edges, padded->r.features.curves.edges[c].size());
    EXPECT_TRUE(padded->r.curves[c].chords.empty());
  }
  // Padding puts three hexes at each convex corner (one per face) instead of one.
  std::uint32_t convex_corners_with_three = 0;
  for (std::size_t i = 0; i < plain->r.vertices.size(); ++i) {
    const VertexCapture& v = plain->r.vertices[i];
    const VertexCapture& w = padded->r.vertices[i];  // same vertex ids: padding appends vertices
    ASSERT_EQ(plain->r.features.vertices[i], padded->r.features.vertices[i]);
    if (v.centroids == 1) convex_corners_with_three += w.centroids == 3;
  }
  EXPECT_EQ(convex_corners_with_three, 10u);  // 12 corners, 2 of them on the concave edge
  // Convex box edges of valence 2 (ideal 1) make the padded sheets irregular.
  double worst = 1;
  for (const SheetQuality& q : padded->r.sheets) worst = std::min(worst, q.regularity());
  EXPECT_LT(worst, 1.0);
}

// The affine warp x' = 1.2x + 0.3y, y' = y + 0.2z, z' = z maps every cube to the same
// parallelepiped with principal axes (1.2, 0, 0), (0.3, 1, 0), (0, 0.2, 1) (times 4). A sheet
// crossing along axis a meets the chords along the two others at the angles between those
// vectors; it stays planar (curvature 0), and lengths along lines keep their ratios (1).
TEST(Constraints, AffineWarpGivesHandComputedOrthogonality) {
  const auto m = measure(warp_grid(make_grid(3, 3, 3), GridWarp::kAffine));
  const std::array<double, 3> ax{1.2, 0, 0}, ay{0.3, 1, 0}, az{0, 0.2, 1};
  const double xy = angle_between(ax, ay), xz = angle_between(ax, az), yz = angle_between(ay, az);
  EXPECT_NEAR(xy, deg(std::acos(0.36 / (1.2 * std::sqrt(1.09)))), 1e-12);
  EXPECT_NEAR(xz, 90.0, 1e-12);
  const std::array<double, 3> expected{std::min(xy, xz), std::min(xy, yz), std::min(xz, yz)};
  for (int a = 0; a < 3; ++a) {
    const SheetQuality& q = m->r.sheets[m->dual.sheet_of_slot(HexId(0), a)];
    EXPECT_NEAR(q.orthogonality.min, expected[a], 1e-9) << a;
    EXPECT_NEAR(q.orthogonality.max, expected[a], 1e-9) << a;
    EXPECT_NEAR(q.curvature.max, 0.0, 1e-6) << a;
    EXPECT_NEAR(q.keystone.min, 1.0, 1e-12) << a;
    EXPECT_NEAR(q.density.min, 1.0, 1e-12) << a;
  }
  EXPECT_NEAR(expected[0], 73.3, 0.05);   // worked out: acos(0.2873) = 73.30 degrees
  EXPECT_NEAR(expected[2], 79.17, 0.05);  // acos(0.2 / (sqrt 1.09 sqrt 1.04)) = 79.17 degrees
  EXPECT_TRUE(m->r.boundary_satisfied());
}

// Two unit cubes side by side in x, the far column (x = 2) raised by 1 in z: the second hex
// is sheared, x axis (1, 0, 1). The z-layer's dual quads have normals (0, 0, 1) and
// (1, 0, 1) x (0, 1, 0) = (-1, 0, 1): curvature 45 degrees at the hinge. The y-layer stays
// flat. In the sheared hex the z chord meets the x chord at 45 degrees.
TEST(Constraints, BentLayerHasHandComputedCurvature) {
  HexMesh m = make_grid(2, 1, 1);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    if (m.coords[3 * v] == 2.0) m.coords[3 * v + 2] += 1.0;
  }
  ConstraintOptions o;
  o.features.angle_deg = 50;  // keep the 45-degree bend of the top and bottom out of the features
  const auto r = measure(m, o);
  const SheetQuality& z = r->r.sheets[r->dual.sheet_of_slot(HexId(0), 2)];
  const SheetQuality& y = r->r.sheets[r->dual.sheet_of_slot(HexId(0), 1)];
  EXPECT_EQ(z.curvature.count, 1u);
  EXPECT_NEAR(z.curvature.max, 45.0, 1e-9);
  EXPECT_EQ(y.curvature.count, 1u);
  EXPECT_NEAR(y.curvature.max, 0.0, 1e-9);
  EXPECT_NEAR(z.orthogonality.min, 45.0, 1e-9);
  EXPECT_NEAR(z.orthogonality.mean, 67.5, 1e-9);
  EXPECT_NEAR(z.orthogonality.max, 90.0, 1e-9);
  EXPECT_NEAR(y.orthogonality.min, 90.0, 1e-9);
  const SheetQuality& x1 = r->r.sheets[r->dual.sheet_of_slot(HexId(1), 0)];
  EXPECT_NEAR(x1.orthogonality.min, 45.0, 1e-9);
  EXPECT_EQ(x1.curvature.count, 0u);  // one hex: no neighbouring dual quad
}

// One hex whose top x-edges are twice as long as its bottom ones (a keystone, [SJ08]
// Fig. 11): the z-layer has x-edges of length 1 and 2 on its two sides, ratio 0.5; the
// other layers see equal opposite edges.
TEST(Constraints, TaperedHexKeystoneRatio) {
  HexMesh m = testing::single_hex();
  for (std::size_t v = 4; v < 8; ++v) m.coords[3 * v] = m.coords[3 * v] * 2 - 0.5;
  const auto r = measure(m);
  EXPECT_NEAR(r->r.sheets[r->dual.sheet_of_slot(HexId(0), 2)].keystone.min, 0.5, 1e-12);
  EXPECT_NEAR(r->r.sheets[r->dual.sheet_of_slot(HexId(0), 0)].keystone.min, 1.0, 1e-12);
  EXPECT_NEAR(r->r.sheets[r->dual.sheet_of_slot(HexId(0), 1)].keystone.min, 1.0, 1e-12);
}

// A column of three hexes with layer thicknesses 1, 2, 1 (z = 0, 1, 3, 4): each z-layer is
// half or twice as thick as its neighbour. The x- and y-layers have no neighbour along x, y.
TEST(Constraints, GradedColumnDensityRatio) {
  HexMesh m = make_grid(1, 1, 3);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    double& z = m.coords[3 * v + 2];
    if (z == 2.0)
      z = 3.0;
    else if (z == 3.0)
      z = 4.0;
  }
  const auto r = measure(m);
  for (std::uint32_t k = 0; k < 3; ++k) {
    const SheetQuality& q = r->r.sheets[r->dual.sheet_of_slot(HexId(k), 2)];
    EXPECT_NEAR(q.density.min, 0.5, 1e-12) << k;
    EXPECT_NEAR(q.density.max, 0.5, 1e-12) << k;
  }
  EXPECT_EQ(r->r.sheets[r->dual.sheet_of_slot(HexId(0), 0)].density.count, 0u);
}

// Two hexes sharing two faces (Fig. 17 in 3D).
TEST(Constraints, DoubletIsFlagged) {
  const auto r = measure(testing::doublet());
  ASSERT_EQ(r->r.hex_doublets.size(), 1u);
  EXPECT_EQ(r->r.hex_doublets[0].hexes[0], HexId(0));
  EXPECT_EQ(r->r.hex_doublets[0].hexes[1], HexId(1));
  EXPECT_EQ(r->r.hex_doublets[0].shared_faces, 2u);
}

// One hex, extruded along y from the quad (0,0) (2,0) (1.1,1.1) (0,2) in the xz-plane: at the
// edge through (1.1, y, 1.1) its two boundary faces meet at 180 - 11.4 degrees, a hex folded
// over an almost flat boundary (Fig. 6c). That edge is not a feature, so both faces belong to
// one surface. The other edges are 90 or about 50.7 degrees.
// The ideal valence of a boundary edge is the solid's angle there over 90 degrees, rounded. Two
// hexes bent by 30 degrees at their shared face: the top edge of the joint sees 150 degrees and
// the bottom one 210, both ideally 2 (150 / 90 = 1.67 rounds up) and both of valence 2; the far
// end's top edge sees 120 degrees and its bottom edge 60, both ideally 1, of valence 1; every other
// edge is a right angle. So every edge is regular: a rule truncating 150 / 90 to 1 would call
// the top joint edge irregular.
TEST(Constraints, IdealBoundaryValenceRoundsTheAngle) {
  HexMesh m;
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const double p[12][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1},
                           {1 + c, 0, -s}, {1 + c, 1, -s}, {1 + c, 0, 1 - s}, {1 + c, 1, 1 - s}};
  for (const auto& q : p) m.add_vertex(q[0], q[1], q[2]);
  m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  m.add_hex({1, 8, 9, 2, 5, 10, 11, 6});
  const auto r = measure(m);
  ASSERT_EQ(r->r.sheets.size(), 4u);
  for (const SheetQuality& q : r->r.sheets) EXPECT_EQ(q.regular_edges, q.edges);
}

TEST(Constraints, NearDoubletAtAlmostFlatBoundaryEdge) {
  HexMesh m;
  const double p[8][3] = {{0, 0, 0}, {2, 0, 0},     {2, 1, 0},     {0, 1, 0},
                          {0, 0, 2}, {1.1, 0, 1.1}, {1.1, 1, 1.1}, {0, 1, 2}};
  for (const auto& q : p) m.add_vertex(q[0], q[1], q[2]);
  m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  const auto r = measure(m);
  ASSERT_EQ(r->r.near_doublets.size(), 1u);
  const NearDoublet& d = r->r.near_doublets[0];
  const auto ends = r->topo.edge_vertices(d.edge);
  EXPECT_EQ(ends[0], VertexId(5));
  EXPECT_EQ(ends[1], VertexId(6));
  EXPECT_NEAR(d.interior_deg, angle_between({0.9, 0, -1.1}, {-1.1, 0, 0.9}), 1e-9);
  EXPECT_NEAR(d.interior_deg, 168.6, 0.05);
  EXPECT_FALSE(r->r.features.is_feature_edge[d.edge.value]);
  const auto faces = boundary_faces_of_edge(r->topo, d.edge);
  EXPECT_EQ(r->r.features.surface_of_face[faces[0].value], r->r.features.surface_of_face[faces[1].value]);
}

// Tags replace the angle test: on a single cube, tagging its four vertical edges (and a
// diagonal, which is no mesh edge) gives four curves, each a single edge whose ends are
// feature vertices; the walls are cut apart along them but still meet over the top and bottom
// quads, so the boundary stays one surface.
TEST(Constraints, TagsReplaceTheAngleTest) {
  FeatureTags tags;
  tags.edges = {{0, 4}, {1, 5}, {2, 6}, {3, 7}, {0, 2}};  // {0,2} is a diagonal: no edge
  tags.corners = {0};
  ConstraintOptions o;
  o.features.tags = &tags;
  const auto r = measure(testing::single_hex(), o);
  EXPECT_TRUE(r->r.features.from_tags);
  EXPECT_EQ(r->r.features.feature_edges.size(), 4u);
  EXPECT_EQ(r->r.features.tag_edges_not_on_boundary, 1u);
  EXPECT_EQ(r->r.features.surface_count, 1u);
  EXPECT_EQ(r->r.features.curves.chains.size(), 4u);
  // Curve ends (valence 1) are vertices: all 8 cube vertices.
  EXPECT_EQ(r->r.features.vertices.size(), 8u);
}

// Tags on a grid name edges by their two ends in either order, and vertices out of range are
// counted as not on the boundary (the edge is found by Topology::edge_between).
TEST(Constraints, TaggedEdgesAreFoundInEitherOrder) {
  const HexMesh g = make_grid(2, 2, 2);  // vertex (i, j, k) = i + 3 j + 9 k
  FeatureTags tags;
  tags.edges = {{1, 0}, {0, 3}, {13, 4}, {0, 99}};  // {13, 4}: interior edge; {0, 99}: no vertex 99
  ConstraintOptions o;
  o.features.tags = &tags;
  const auto r = measure(g, o);
  EXPECT_EQ(r->r.features.feature_edges.size(), 2u);
  EXPECT_EQ(r->r.features.tag_edges_not_on_boundary, 2u);
  EXPECT_EQ(r->r.features.feature_edges[0], r->topo.edge_between(VertexId(0), VertexId(1)));
}

// The feature curves traced on the feature edges alone are trace_edge_chains' chains: same
// numbering, ends, closedness, edge and vertex order, with the features' own stops, with no
// stop (closed loops) and with every vertex a stop, on the feature edges and on all boundary edges.
void expect_same_chains(const Topology& t, const std::vector<EdgeId>& edges, const std::vector<std::uint8_t>& stop) {
  const detail::EdgeChains a = detail::trace_edge_chains(t, edges, stop);
  const detail::EdgeChains b = detail::trace_feature_curves(t, edges, stop);
  ASSERT_EQ(a.chains.size(), b.chains.size());
  for (std::size_t c = 0; c < a.chains.size(); ++c) {
    EXPECT_EQ(a.chains[c].closed, b.chains[c].closed);
    EXPECT_EQ(a.chains[c].front, b.chains[c].front);
    EXPECT_EQ(a.chains[c].back, b.chains[c].back);
  }
  EXPECT_EQ(a.edges.offsets, b.edges.offsets);
  EXPECT_EQ(a.edges.items, b.edges.items);
  EXPECT_EQ(a.vertices.offsets, b.vertices.offsets);
  EXPECT_EQ(a.vertices.items, b.vertices.items);
  EXPECT_TRUE(b.chain_of_edge.empty());
}

TEST(Constraints, FeatureCurvesTracedAloneMatchTraceEdgeChains) {
  // The ring of 16 blocks turns by 22.5 degrees per block: its four circles are closed curves.
  const std::vector<HexMesh> meshes = {make_grid(3, 4, 5), testing::hex_ring(16),
                                       make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}}, 2)};
  std::size_t closed = 0;
  for (const HexMesh& m : meshes) {
    const auto r = measure(m);
    const Topology& t = r->topo;
    std::vector<std::uint8_t> stop(t.vertex_count(), 0);
    for (VertexId v : r->r.features.vertices) stop[v.value] = 1;
    std::vector<EdgeId> boundary;
    for (EdgeId e : t.edges()) {
      if (t.edge_on_boundary(e)) boundary.push_back(e);
    }
    for (const auto* edges : {&r->r.features.feature_edges, &boundary}) {
      expect_same_chains(t, *edges, stop);
      expect_same_chains(t, *edges, std::vector<std::uint8_t>(t.vertex_count(), 0));
      expect_same_chains(t, *edges, std::vector<std::uint8_t>(t.vertex_count(), 1));
    }
    for (const auto& c : detail::trace_feature_curves(t, r->r.features.feature_edges,
                                                      std::vector<std::uint8_t>(t.vertex_count(), 0)).chains)
      closed += c.closed;
  }
  EXPECT_GT(closed, 0u);
}

}  // namespace
}  // namespace hexproof
