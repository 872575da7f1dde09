#include "generators/cut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/grid.h"
#include "reference/dual/fine_dual.h"
#include "validators/validate.h"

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

// A 6^3 grid cut by a sphere of radius 2 around its centre: the hexes inside are those whose
// centroid is within 2 of the centre (no centroid lies near the sphere); one new sheet, one new
// hex per interface quad, and the projected interface vertices lie on the sphere.
TEST(Cut, GridCutBySphere) {
  const HexMesh g = make_grid(6, 6, 6);
  const CutResult r = cut(g, ball(3, 3, 3, 2));
  std::vector<std::uint8_t> inside(g.hex_count(), 0);
  for (std::uint32_t k = 0; k < 6; ++k)
    for (std::uint32_t j = 0; j < 6; ++j)
      for (std::uint32_t i = 0; i < 6; ++i) {
        const double dx = i + 0.5 - 3, dy = j + 0.5 - 3, dz = k + 0.5 - 3;
        inside[i + 6 * (j + 6 * k)] = dx * dx + dy * dy + dz * dz < 4;
      }
  EXPECT_EQ(inside, hexes_inside_surface(g, ball(3, 3, 3, 2)));
  std::size_t quads = 0;  // faces between an inside and an outside hex
  for (std::uint32_t h = 0; h < g.hex_count(); ++h) {
    const std::uint32_t i = h % 6, j = h / 6 % 6, k = h / 36;
    if (i + 1 < 6) quads += inside[h] != inside[h + 1];
    if (j + 1 < 6) quads += inside[h] != inside[h + 6];
    if (k + 1 < 6) quads += inside[h] != inside[h + 36];
  }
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

// A sphere around a corner of the grid: the shrink set reaches the mesh boundary, where the
// interface vertices stay (so the domain keeps its shape); the new sheet ends on the boundary.
TEST(Cut, SurfaceCrossingTheBoundary) {
  const HexMesh g = make_grid(4, 4, 4);
  const CutResult r = cut(g, ball(0, 0, 0, 2.3));
  EXPECT_GT(r.on_mesh_boundary, 0u);
  EXPECT_EQ(sheets(r.mesh), sheets(g) + 1);
  const Topology t = Topology::build(r.mesh);
  EXPECT_TRUE(validate(r.mesh, t).valid());
  // Inner copies of those vertices slide along the boundary: every boundary vertex of the
  // result is still on a face of the box.
  for (std::uint32_t v = 0; v < r.mesh.vertex_count(); ++v) {
    if (!t.vertex_on_boundary(VertexId(v))) continue;
    const Point3 p = r.mesh.point(VertexId(v));
    EXPECT_NEAR(std::min({p.x, 4 - p.x, p.y, 4 - p.y, p.z, 4 - p.z}), 0.0, 1e-12) << "vertex " << v;
  }
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const Point3 p = g.point(VertexId(v));
    if (p.x == 0 || p.y == 0 || p.z == 0 || p.x == 4 || p.y == 4 || p.z == 4) {
      EXPECT_EQ(r.mesh.point(VertexId(v)).x, p.x);
      EXPECT_EQ(r.mesh.point(VertexId(v)).y, p.y);
      EXPECT_EQ(r.mesh.point(VertexId(v)).z, p.z);
    }
  }
}

TEST(Cut, RefusesSurfacesThatCutNothing) {
  const HexMesh g = make_grid(2, 2, 2);
  EXPECT_THROW(cut(g, ball(10, 10, 10, 1)), std::invalid_argument);
  EXPECT_THROW(cut(g, ball(1, 1, 1, 10)), std::invalid_argument);
  TriangleSurface open = ball(1, 1, 1, 0.7);
  open.triangles.pop_back();
  EXPECT_THROW(cut(g, open), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
