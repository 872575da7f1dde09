#include "generators/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "generators/extrude.h"
#include "generators/quad_surface_reader.h"
#include "generators/revolve.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/errors.h"
#include "support/test_meshes.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

ValidationReport validated(const HexMesh& m) {
  const Topology t = Topology::build(m);
  return validate(m, t);
}

std::size_t interior_edges_of_valence(const HexMesh& m, std::uint32_t valence) {
  const Topology t = Topology::build(m);
  std::size_t n = 0;
  for (std::uint32_t e = 0; e < t.edge_count(); ++e) {
    n += !t.edge_on_boundary(EdgeId(e)) && t.edge_valence(EdgeId(e)) == valence;
  }
  return n;
}

// The general sweep reproduces the older fan extrusion byte for byte (the golden files rely on
// `sweep --fan K --layers L`, now routed through it).
TEST(Sweep, FanExtrusionMatchesExtrude) {
  SweepOptions o;
  o.layers = 2;
  o.height = 2;
  EXPECT_EQ(sweep(builtin_quads("fan", 5), o), extrude(polygon_fan(5), 2));
}

// The O-grid disk: n^2 + 4 n r quads; the four inner-square corners have valence 3, so an
// extrusion has 4 interior singular edge columns of valence 3.
TEST(Sweep, DiskIsAnOGrid) {
  const QuadSurface d = builtin_quads("disk", 4);
  EXPECT_EQ(d.quads.size(), 16u + 4 * 4 * 2);
  EXPECT_EQ(d.points.size() / 3, 25u + 2 * 16);
  SweepOptions o;
  o.layers = 3;
  const HexMesh m = sweep(d, o);
  EXPECT_EQ(m.hex_count(), 3 * d.quads.size());
  EXPECT_EQ(m.vertex_count(), 4 * d.points.size() / 3);
  const ValidationReport r = validated(m);
  EXPECT_TRUE(r.valid());
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.2);
  EXPECT_EQ(interior_edges_of_valence(m, 3), 4u * 3);
  EXPECT_EQ(r.euler_volume, 1);
}

// Revolving an annulus through a full loop gives a thick torus shell (Euler characteristic 0);
// a partial revolution of a disk is a ball (1).
TEST(Sweep, RevolutionsHaveTheRightTopology) {
  SweepOptions loop;
  loop.revolve = true;
  loop.layers = 10;
  const HexMesh shell = sweep(place_for_revolve(builtin_quads("annulus", 2), 2.5), loop);
  EXPECT_EQ(shell.hex_count(), 10u * 2 * 8);
  EXPECT_EQ(shell.vertex_count(), 10u * 3 * 8);  // the last layer is glued to the first
  ValidationReport r = validated(shell);
  EXPECT_TRUE(r.valid());
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
  EXPECT_EQ(r.euler_volume, 0);
  SweepOptions part = loop;
  part.angle_degrees = 90;
  const HexMesh wedge = sweep(place_for_revolve(builtin_quads("disk", 2), 2.0), part);
  EXPECT_EQ(wedge.vertex_count(), 11u * builtin_quads("disk", 2).points.size() / 3);
  r = validated(wedge);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.euler_volume, 1);
}

// A closed revolution of the one-cell square whose total twist is a quarter turn has the sheets
// of the older quarter-turn revolve: one self-intersecting sheet across the section; a half
// turn gives non-orientable (Moebius) sheets.
TEST(Sweep, TwistedLoopsGiveSelfIntersectingAndMoebiusSheets) {
  for (std::uint32_t quarter_turns : {1u, 2u}) {
    SCOPED_TRACE(quarter_turns);
    SweepOptions o;
    o.revolve = true;
    o.layers = 12;
    o.twist_degrees = 90.0 * quarter_turns / 12;
    const HexMesh m = sweep(place_for_revolve(builtin_quads("square", 1), 2.5), o);
    EXPECT_TRUE(validated(m).valid());
    const Topology ta = Topology::build(m);
    const HexMesh reference = revolve_square(1, 12, quarter_turns);
    const Topology tb = Topology::build(reference);
    const FineDual da = FineDual::build(ta), db = FineDual::build(tb);
    ASSERT_EQ(da.sheet_count(), db.sheet_count());
    std::size_t crossing = 0, moebius = 0;
    for (std::uint32_t s = 0; s < da.sheet_count(); ++s) {
      crossing += da.sheet(s).self_intersecting();
      moebius += !da.sheet(s).orientable;
    }
    std::size_t crossing_ref = 0, moebius_ref = 0;
    for (std::uint32_t s = 0; s < db.sheet_count(); ++s) {
      crossing_ref += db.sheet(s).self_intersecting();
      moebius_ref += !db.sheet(s).orientable;
    }
    EXPECT_EQ(crossing, crossing_ref);
    EXPECT_EQ(moebius, moebius_ref);
    EXPECT_GT(quarter_turns == 1 ? crossing : moebius, 0u);
  }
}

// The total twist of a closed loop must be a symmetry of the section: the disk has quarter-turn
// symmetry but not an eighth of a turn.
TEST(Sweep, ClosedTwistMustBeASymmetry) {
  SweepOptions o;
  o.revolve = true;
  o.layers = 16;
  o.twist_degrees = 90.0 / 16;
  EXPECT_TRUE(validated(sweep(place_for_revolve(builtin_quads("disk", 2), 3.0), o)).valid());
  o.twist_degrees = 45.0 / 16;
  EXPECT_THROW(sweep(place_for_revolve(builtin_quads("disk", 2), 3.0), o), std::invalid_argument);
}

// A twisted extrusion turns each layer about the axis.
TEST(Sweep, TwistTurnsEachLayer) {
  SweepOptions o;
  o.layers = 4;
  o.height = 2;
  o.twist_degrees = 10;
  const HexMesh m = sweep(builtin_quads("disk", 3), o);
  const ValidationReport r = validated(m);
  EXPECT_TRUE(r.valid());
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
  // The top layer's first point is the bottom one turned by 40 degrees about z.
  const Point3 top = m.point(VertexId(static_cast<std::uint32_t>(4 * (m.vertex_count() / 5))));
  const Point3 bottom = m.point(VertexId(0));
  EXPECT_NEAR(std::atan2(top.y, top.x) - std::atan2(bottom.y, bottom.x), 40 * std::numbers::pi / 180, 1e-9);
  EXPECT_NEAR(top.z, 2.0, 1e-12);
}

// A hex that would come out inverted is refused: a dart-shaped (non-convex) quad faces the
// sweep as a whole, but its reflex corner gives a negative corner Jacobian.
TEST(Sweep, InvertedHexesAreRefused) {
  QuadSurface dart;
  dart.points = {0, 0, 0, 2, 0, 0, 0.5, 0.5, 0, 0, 2, 0};
  dart.quads = {{0, 1, 2, 3}};
  EXPECT_THROW(sweep(dart, {}), std::invalid_argument);
  dart.points[6] = dart.points[7] = 1.5;  // convex again
  EXPECT_NO_THROW(sweep(dart, {}));
}

// A bent (non-planar) strip from an .obj, with one quad stored the other way round: oriented
// consistently, extruded along its average normal, valid; along a given direction too.
TEST(Sweep, NonPlanarObjExtrudesAlongTheAverageNormal) {
  const auto path = testing::write_temp("bent.obj",
                                        "# a strip bent along x = 1\n"
                                        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                        "v 2 0 0.5\nv 2 1 0.5\n"
                                        "vt 0 0\n"
                                        "f 1/1 2/1 3/1 4/1\n"
                                        "f 2 3 6 5\n");  // reversed: 2-3 runs the same way as in face 1
  const QuadSurface s = read_quad_surface(path);
  ASSERT_EQ(s.quads.size(), 2u);
  SweepOptions o;
  o.layers = 2;
  o.height = 0.5;
  const HexMesh m = sweep(s, o);
  const ValidationReport r = validated(m);
  EXPECT_TRUE(r.valid()) << format_summary(r);
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
  // The average normal leans away from +z towards -x (the second quad tilts up).
  const Point3 lifted = m.point(VertexId(6));  // point 0, one layer up
  EXPECT_LT(lifted.x, 0.0);
  EXPECT_GT(lifted.z, 0.0);
  o.direction = {0, 0, -1};  // the other way: the surface is flipped to face it
  EXPECT_TRUE(validated(sweep(s, o)).valid());
  o.direction = {1, 0, 0};  // the first quad lies along x: it would fold
  EXPECT_THROW(sweep(s, o), std::invalid_argument);
}

TEST(Sweep, MeditQuadSurfaceIsRead) {
  const auto path = testing::write_temp("square.mesh",
                                        "MeshVersionFormatted 2\nDimension 2\nVertices\n5\n"
                                        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n9 9 1\n"
                                        "Edges\n1\n1 2 0\n"
                                        "Quadrilaterals\n1\n1 2 3 4 0\nEnd\n");
  const QuadSurface s = read_quad_surface(path);
  EXPECT_EQ(s.points.size(), 12u);  // the unused fifth vertex is dropped
  SweepOptions o;
  o.layers = 3;
  EXPECT_EQ(sweep(s, o).hex_count(), 3u);
}

// Bad quad files: the error names the file and the line.
TEST(Sweep, BadQuadFilesNameTheLine) {
  auto line_of = [](const std::string& name, const std::string& text) -> std::uint64_t {
    try {
      read_quad_surface(testing::write_temp(name, text));
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      return e.position();
    }
    ADD_FAILURE() << name << " was accepted";
    return 0;
  };
  EXPECT_EQ(line_of("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 4u);
  EXPECT_EQ(line_of("far.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n\nf 1 2 3 7\n"), 6u);
  EXPECT_EQ(line_of("nan.obj", "v 0 0 0\nv 1 nan 0\n"), 2u);
  EXPECT_EQ(line_of("far.mesh",
                    "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
                    "Quadrilaterals\n2\n1 2 3 4 0\n1 2 3 9 0\nEnd\n"),
            12u);
  EXPECT_EQ(line_of("min.mesh",
                    "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
                    "Quadrilaterals\n1\n1 2 3 -9223372036854775808 0\nEnd\n"),
            11u);
  EXPECT_EQ(line_of("tri.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n0\nTriangles\n1\n1 2 3 0\n"), 6u);
  EXPECT_EQ(line_of("word.mesh", "MeshVersionFormatted 1\nDimension 3\nBogus 3\n"), 3u);
  EXPECT_EQ(line_of("word2.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n1 x 0 0\n"), 6u);
  EXPECT_THROW(read_quad_surface(testing::write_temp("x.ply", "ply\n")), ParseError);
}

// Not a manifold or not orientable: refused before any hex is made.
TEST(Sweep, RefusesBadSurfaces) {
  QuadSurface fin;  // three quads on one edge
  fin.points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, -1, 0, 0, -1, 0, 0, 0, 1, 1, 0, 1};
  fin.quads = {{0, 1, 2, 3}, {0, 5, 4, 1}, {0, 1, 7, 6}};
  EXPECT_THROW(sweep(fin, {}), std::invalid_argument);
  EXPECT_THROW(builtin_quads("teapot", 3), std::invalid_argument);
  EXPECT_THROW(builtin_quads("fan", 2), std::invalid_argument);
  SweepOptions closed_short;
  closed_short.revolve = true;
  closed_short.layers = 2;
  EXPECT_THROW(sweep(place_for_revolve(builtin_quads("square", 1), 2), closed_short), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
