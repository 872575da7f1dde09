#include "generators/cut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/grid.h"
#include "reference/dual/fine_dual.h"
#include "reference/io/mesh_io.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

TriangleSurface ball(double cx, double cy, double cz, double r) {
  TriangleSurface s = sphere_surface(3);
  for (std::size_t p = 0; p < s.points.size() / 3; ++p) {
    s.points[3 * p] = cx + r * s.points[3 * p];
    s.points[3 * p + 1] = cy + r * s.points[3 * p + 1];
    s.points[3 * p + 2] = cz + r * s.points[3 * p + 2];
  }
  return s;
}

std::size_t sheets(const HexMesh& m) {
  const Topology t = Topology::build(m);
  return FineDual::build(t).sheet_count();
}

CutOptions with_layers(int layers) {
  CutOptions o;
  o.layers = layers;
  return o;
}

// The hexes of the 6^3 grid whose centroid is within 2 of its centre, and the number of faces
// between one of them and another hex.
std::vector<std::uint8_t> grid_ball(std::size_t* quads) {
  std::vector<std::uint8_t> inside(216, 0);
  for (std::uint32_t k = 0; k < 6; ++k)
    for (std::uint32_t j = 0; j < 6; ++j)
      for (std::uint32_t i = 0; i < 6; ++i) {
        const double dx = i + 0.5 - 3, dy = j + 0.5 - 3, dz = k + 0.5 - 3;
        inside[i + 6 * (j + 6 * k)] = dx * dx + dy * dy + dz * dz < 4;
      }
  *quads = 0;
  for (std::uint32_t h = 0; h < 216; ++h) {
    const std::uint32_t i = h % 6, j = h / 6 % 6, k = h / 36;
    if (i + 1 < 6) *quads += inside[h] != inside[h + 1];
    if (j + 1 < 6) *quads += inside[h] != inside[h + 6];
    if (k + 1 < 6) *quads += inside[h] != inside[h + 36];
  }
  return inside;
}

// A 6^3 grid cut by a sphere of radius 2 around its centre: the hexes inside are those whose
// centroid is within 2 of the centre (no centroid lies near the sphere); one new sheet, one new
// hex per interface quad, and the projected interface vertices lie on the sphere.
TEST(Cut, OneSheetGridCutBySphere) {
  const HexMesh g = make_grid(6, 6, 6);
  const CutResult r = cut(g, ball(3, 3, 3, 2), with_layers(1));
  std::size_t quads = 0;  // faces between an inside and an outside hex
  const std::vector<std::uint8_t> inside = grid_ball(&quads);
  EXPECT_EQ(inside, hexes_inside_surface(g, ball(3, 3, 3, 2)));
  EXPECT_EQ(r.shrink_hexes, static_cast<std::size_t>(std::count(inside.begin(), inside.end(), 1)));
  EXPECT_EQ(r.interface_quads, quads);
  EXPECT_EQ(r.mesh.hex_count(), g.hex_count() + quads);
  EXPECT_EQ(sheets(r.mesh), sheets(g) + 1);
  const Topology t = Topology::build(r.mesh);
  const ValidationReport report = validate(r.mesh, t);
  EXPECT_TRUE(report.valid()) << format_summary(report);
  EXPECT_GT(report.quality.min_scaled_jacobian, 0.0);
  EXPECT_EQ(r.projected + r.partly_projected + r.not_projected + r.on_mesh_boundary, r.interface_vertices);
  EXPECT_EQ(r.on_mesh_boundary, 0u);
  // Most vertices reach the surface; the others stop part of the way (re-entrant corners of
  // the shrink set), and none moves away from it.
  EXPECT_GT(r.projected, r.interface_vertices / 3) << r.partly_projected << " partly, " << r.not_projected << " not";
  ASSERT_EQ(r.projected_vertices.size(), r.projected);
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const Point3 a = g.point(VertexId(v)), b = r.mesh.point(VertexId(v));
    const double before = std::abs(std::hypot(a.x - 3, a.y - 3, a.z - 3) - 2);
    const double after = std::abs(std::hypot(b.x - 3, b.y - 3, b.z - 3) - 2);
    EXPECT_LE(after, before + 0.03) << "vertex " << v;
  }
  for (std::uint32_t v : r.projected_vertices) {
    const Point3 p = r.mesh.point(VertexId(v));
    const double d = std::hypot(p.x - 3, p.y - 3, p.z - 3);
    EXPECT_NEAR(d, 2.0, 0.03) << "vertex " << v;  // the polyhedral sphere lies within 0.03 of the round one
  }
  // The vertex (5,3,3) of the shrink set's face was 2 from the centre and stays there; (4,4,4),
  // a re-entrant corner sqrt(3) from the centre, moves outwards along the diagonal.
  const std::uint32_t corner = 4 + 7 * (4 + 7 * 4);
  const Point3 p = r.mesh.point(VertexId(corner));
  EXPECT_NEAR(p.x, p.y, 1e-9);
  EXPECT_NEAR(p.y, p.z, 1e-9);
  EXPECT_GT(p.x, 4.0);
}

// The domain keeps its shape: every boundary vertex of the cut 4^3 grid is still on a face of
// the box (inner copies slide along it), and the old boundary vertices did not move.
void expect_box_boundary_kept(const HexMesh& g, const HexMesh& cut_mesh, const Topology& t) {
  for (std::uint32_t v = 0; v < cut_mesh.vertex_count(); ++v) {
    if (!t.vertex_on_boundary(VertexId(v))) continue;
    const Point3 p = cut_mesh.point(VertexId(v));
    EXPECT_NEAR(std::min({p.x, 4 - p.x, p.y, 4 - p.y, p.z, 4 - p.z}), 0.0, 1e-12) << "vertex " << v;
  }
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const Point3 p = g.point(VertexId(v));
    if (p.x == 0 || p.y == 0 || p.z == 0 || p.x == 4 || p.y == 4 || p.z == 4) {
      EXPECT_EQ(cut_mesh.point(VertexId(v)).x, p.x);
      EXPECT_EQ(cut_mesh.point(VertexId(v)).y, p.y);
      EXPECT_EQ(cut_mesh.point(VertexId(v)).z, p.z);
    }
  }
}

// A sphere around a corner of the grid: the shrink set reaches the mesh boundary, where the
// interface vertices stay (so the domain keeps its shape); the new sheet ends on the boundary.
TEST(Cut, OneSheetSurfaceCrossingTheBoundary) {
  const HexMesh g = make_grid(4, 4, 4);
  const CutResult r = cut(g, ball(0, 0, 0, 2.3), with_layers(1));
  EXPECT_GT(r.on_mesh_boundary, 0u);
  EXPECT_EQ(sheets(r.mesh), sheets(g) + 1);
  const Topology t = Topology::build(r.mesh);
  EXPECT_TRUE(validate(r.mesh, t).valid());
  // Inner copies of those vertices slide along the boundary.
  expect_box_boundary_kept(g, r.mesh, t);
}

// The seed's form on the same input: the pillow diced into two sheets (one on each side of the
// surface), two new hexes per interface quad, and the middle vertices (of the quads between
// the two sheets) on the sphere, many more of them than the one-sheet form gets there.
TEST(Cut, TwoSheetsGridCutBySphere) {
  const HexMesh g = make_grid(6, 6, 6);
  const CutResult one = cut(g, ball(3, 3, 3, 2), with_layers(1));
  const CutResult r = cut(g, ball(3, 3, 3, 2));  // two layers by default
  std::size_t quads = 0;
  const std::vector<std::uint8_t> inside = grid_ball(&quads);
  EXPECT_EQ(r.shrink_hexes, static_cast<std::size_t>(std::count(inside.begin(), inside.end(), 1)));
  EXPECT_EQ(r.interface_quads, quads);
  EXPECT_EQ(r.mesh.hex_count(), g.hex_count() + 2 * quads);
  EXPECT_EQ(sheets(r.mesh), sheets(g) + 2);
  const Topology t = Topology::build(r.mesh);
  const ValidationReport report = validate(r.mesh, t);
  EXPECT_TRUE(report.valid()) << format_summary(report);
  // The no-worse smoothing of the two layers lifts the hexes where gaps narrowed (0.02 without it).
  EXPECT_GT(report.quality.min_scaled_jacobian, 0.2);
  EXPECT_EQ(r.interface_vertices, one.interface_vertices);
  EXPECT_EQ(r.projected + r.partly_projected + r.not_projected + r.on_mesh_boundary, r.interface_vertices);
  EXPECT_EQ(r.on_mesh_boundary, 0u);
  EXPECT_EQ(r.projected, r.interface_vertices) << r.partly_projected << " partly, " << r.not_projected << " not";
  EXPECT_GE(r.projected, one.projected + 30) << "one sheet: " << one.projected;
  ASSERT_EQ(r.projected_vertices.size(), r.projected);
  for (std::uint32_t v : r.projected_vertices) {
    EXPECT_GE(v, g.vertex_count() + r.interface_vertices) << "not a middle vertex";  // dice appends them
    const Point3 p = r.mesh.point(VertexId(v));
    EXPECT_NEAR(std::hypot(p.x - 3, p.y - 3, p.z - 3), 2.0, 0.03) << "vertex " << v;
  }
  // Only interface vertices move (the rest of the input keeps its place), and they end up
  // outside the sphere, a gap away, so the old hexes stay outside it.
  std::vector<std::uint8_t> in_shrink(g.vertex_count(), 0), in_rest(g.vertex_count(), 0);
  for (std::uint32_t h = 0; h < g.hex_count(); ++h) {
    for (std::uint32_t v : g.hex(HexId(h))) (inside[h] ? in_shrink : in_rest)[v] = 1;
  }
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const Point3 a = g.point(VertexId(v)), b = r.mesh.point(VertexId(v));
    if (a.x == b.x && a.y == b.y && a.z == b.z) continue;
    EXPECT_TRUE(in_shrink[v] && in_rest[v]) << "vertex " << v << " off the interface moved";
    EXPECT_GT(std::hypot(b.x - 3, b.y - 3, b.z - 3), 2.0 - 0.03) << "vertex " << v;
  }
}

TEST(Cut, TwoSheetsAreDeterministic) {
  const HexMesh g = make_grid(5, 6, 4);
  const TriangleSurface s = ball(2.4, 3.1, 2.2, 1.7);
  const CutResult a = cut(g, s), b = cut(g, s);
  EXPECT_EQ(write_mesh_bytes(a.mesh, MeshFormat::kMedit, false), write_mesh_bytes(b.mesh, MeshFormat::kMedit, false));
  EXPECT_EQ(a.projected_vertices, b.projected_vertices);
  EXPECT_EQ(sheets(a.mesh), sheets(g) + 2);
  EXPECT_EQ(a.mesh.hex_count(), g.hex_count() + 2 * a.interface_quads);
  // Off-centre and crossing the boundary: every middle vertex off the boundary gets there (the
  // one-sheet form gets 35 of those 45 here).
  EXPECT_EQ(a.projected + a.on_mesh_boundary, a.interface_vertices)
      << a.partly_projected << " partly, " << a.not_projected << " not";
  const Topology t = Topology::build(a.mesh);
  const ValidationReport report = validate(a.mesh, t);
  EXPECT_TRUE(report.valid()) << format_summary(report);
  EXPECT_GT(report.quality.min_scaled_jacobian, 0.0);
}

// A sphere around a corner of the grid: the two new sheets end on the mesh boundary, where the
// interface vertices and their middle vertices keep their place and the inner copies slide
// along the boundary; every other middle vertex reaches the sphere.
TEST(Cut, TwoSheetsSurfaceCrossingTheBoundary) {
  const HexMesh g = make_grid(4, 4, 4);
  const CutResult one = cut(g, ball(0, 0, 0, 2.3), with_layers(1));
  const CutResult r = cut(g, ball(0, 0, 0, 2.3));
  EXPECT_GT(r.on_mesh_boundary, 0u);
  EXPECT_EQ(r.on_mesh_boundary, one.on_mesh_boundary);
  EXPECT_EQ(sheets(r.mesh), sheets(g) + 2);
  EXPECT_EQ(r.mesh.hex_count(), g.hex_count() + 2 * r.interface_quads);
  const Topology t = Topology::build(r.mesh);
  const ValidationReport report = validate(r.mesh, t);
  EXPECT_TRUE(report.valid()) << format_summary(report);
  EXPECT_GT(report.quality.min_scaled_jacobian, 0.0);
  EXPECT_GE(r.projected, one.projected);
  EXPECT_EQ(r.projected + r.on_mesh_boundary, r.interface_vertices)
      << r.partly_projected << " partly, " << r.not_projected << " not";
  for (std::uint32_t v : r.projected_vertices) {
    const Point3 p = r.mesh.point(VertexId(v));
    EXPECT_NEAR(std::hypot(p.x, p.y, p.z), 2.3, 0.03 * 2.3) << "vertex " << v;
  }
  expect_box_boundary_kept(g, r.mesh, t);
}

// Two disjoint spheres (one closed surface with two pieces): two pillow sheets, each diced.
TEST(Cut, TwoSheetsPerPieceOfTheInterface) {
  const HexMesh g = make_grid(10, 5, 5);
  TriangleSurface s = ball(2.5, 2.5, 2.5, 1.6);
  const TriangleSurface other = ball(7.5, 2.5, 2.5, 1.6);
  const auto base = static_cast<std::uint32_t>(s.points.size() / 3);
  s.points.insert(s.points.end(), other.points.begin(), other.points.end());
  for (auto tri : other.triangles) s.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
  const CutResult r = cut(g, s);
  EXPECT_EQ(sheets(r.mesh), sheets(g) + 4);
  EXPECT_EQ(r.mesh.hex_count(), g.hex_count() + 2 * r.interface_quads);
  const Topology t = Topology::build(r.mesh);
  const ValidationReport report = validate(r.mesh, t);
  EXPECT_TRUE(report.valid()) << format_summary(report);
  EXPECT_GT(report.quality.min_scaled_jacobian, 0.0);
}

TEST(Cut, RefusesSurfacesThatCutNothing) {
  const HexMesh g = make_grid(2, 2, 2);
  EXPECT_THROW(cut(g, ball(10, 10, 10, 1)), std::invalid_argument);
  EXPECT_THROW(cut(g, ball(1, 1, 1, 10)), std::invalid_argument);
  TriangleSurface open = ball(1, 1, 1, 0.7);
  open.triangles.pop_back();
  EXPECT_THROW(cut(g, open), std::invalid_argument);
  EXPECT_THROW(cut(g, ball(1, 1, 1, 0.7), with_layers(3)), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
