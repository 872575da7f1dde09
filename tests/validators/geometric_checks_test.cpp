#include "validators/geometric_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "generators/grid.h"
#include "reference/mesh/reference_cell.h"
#include "support/test_meshes.h"
#include "validators/report_helpers.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::check;
using testing::failed_checks;
using testing::validate_mesh;
using Names = std::set<std::string>;

std::array<Point3, 8> unit_cube() { return hex_points(testing::single_hex(), HexId(0)); }

// det(b - a, c - a, d - a) evaluated the plain way, in double: what a validator without exact
// predicates would decide on.
// Plain double arithmetic, one rounding per operation: `volatile` keeps the compiler from
// contracting products into fused multiply-adds (clang does by default), which would change
// the roundings this test is about.
double naive_det(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  volatile double p1 = vy * wz, p2 = vz * wy, p3 = vx * wz, p4 = vz * wx, p5 = vx * wy, p6 = vy * wx;
  volatile double m1 = p1 - p2, m2 = p3 - p4, m3 = p5 - p6;
  volatile double t1 = ux * m1, t2 = uy * m2, t3 = uz * m3;
  volatile double s = t1 - t2;
  return s + t3;
}

// The same determinant exactly, for integer coordinates below 2^41 (terms stay below 2^126).
int exact_sign_of_integers(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  __extension__ typedef __int128 i128;  // GCC and Clang; -Wpedantic wants the marker
  auto i = [](double x) { return static_cast<i128>(static_cast<long long>(x)); };
  const i128 ux = i(b.x) - i(a.x), uy = i(b.y) - i(a.y), uz = i(b.z) - i(a.z);
  const i128 vx = i(c.x) - i(a.x), vy = i(c.y) - i(a.y), vz = i(c.z) - i(a.z);
  const i128 wx = i(d.x) - i(a.x), wy = i(d.y) - i(a.y), wz = i(d.z) - i(a.z);
  const i128 det = ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

TEST(GeometricChecks, UnitCube) {
  const HexGeometry g = hex_geometry(unit_cube());
  for (int c = 0; c < 8; ++c) {
    EXPECT_EQ(g.corner_jacobian[c], 1.0) << c;
    EXPECT_EQ(g.corner_sign[c], 1) << c;
  }
  EXPECT_DOUBLE_EQ(g.scaled_jacobian, 1.0);
  EXPECT_FALSE(g.inverted());
  EXPECT_FALSE(g.degenerate());
}

// A 2 x 3 x 4 box: every corner determinant is the volume 24; scaling does not change the
// scaled Jacobian.
TEST(GeometricChecks, ScaledBox) {
  auto p = unit_cube();
  for (Point3& q : p) q = {2 * q.x, 3 * q.y, 4 * q.z};
  const HexGeometry g = hex_geometry(p);
  for (int c = 0; c < 8; ++c) EXPECT_DOUBLE_EQ(g.corner_jacobian[c], 24.0) << c;
  EXPECT_DOUBLE_EQ(g.scaled_jacobian, 1.0);
}

// Shear x += s z with s = 1: the map has determinant 1, so every corner determinant is 1. At
// every corner two edge vectors are unit and orthogonal and the third, (+-1, 0, +-1) along the
// sheared z direction, has length sqrt(2) and unit-normalised determinant 1/sqrt(2); the centre
// axes (4,0,0), (0,4,0), (4,0,4) give the same. So the scaled Jacobian is 1/sqrt(2).
TEST(GeometricChecks, ShearedCube) {
  auto p = unit_cube();
  for (Point3& q : p) q.x += q.z;
  const HexGeometry g = hex_geometry(p);
  for (int c = 0; c < 8; ++c) EXPECT_DOUBLE_EQ(g.corner_jacobian[c], 1.0) << c;
  EXPECT_NEAR(g.scaled_jacobian, 1 / std::sqrt(2.0), 1e-15);
}

// Vertex 6 pulled out from (1,1,1) to (2,2,2). Worked by hand:
//   corner 6: vectors to 5, 7, 2 are (-1,-2,-1), (-2,-1,-1), (-1,-1,-2): determinant 4, all three
//             of length sqrt(6), normalised 4 / 6^(3/2) = 0.27217...
//   corners 2, 5, 7: two unit axis vectors and (1,1,2)-like of length sqrt(6): determinant 2,
//             normalised 2 / sqrt(6)
//   corners 0, 1, 3, 4: untouched unit corners, 1
//   centre: axes (5,1,1), (1,5,1), (1,1,5): det 112 / 27^(3/2) = 0.7983...
// so the scaled Jacobian is corner 6's 2 / (3 sqrt(6)).
TEST(GeometricChecks, OneVertexPulledOut) {
  auto p = unit_cube();
  p[6] = {2, 2, 2};
  const HexGeometry g = hex_geometry(p);
  const std::array<double, 8> expected{1, 1, 2, 1, 1, 2, 4, 2};
  for (int c = 0; c < 8; ++c) EXPECT_DOUBLE_EQ(g.corner_jacobian[c], expected[c]) << c;
  EXPECT_NEAR(g.scaled_jacobian, 2 / (3 * std::sqrt(6.0)), 1e-15);
}

// OneVertexPulledOut for each corner in turn: corner v moved from p to p + 2 (p - centre), by
// symmetry the same values, corner v's own term 4 / 6^(3/2) the minimum, so a corner whose term
// is left out of the minimum or computed from the wrong neighbours shows.
TEST(GeometricChecks, EachCornerPulledOutInTurn) {
  for (int v = 0; v < 8; ++v) {
    SCOPED_TRACE(v);
    auto p = unit_cube();
    p[v] = {3 * p[v].x - 1, 3 * p[v].y - 1, 3 * p[v].z - 1};
    const HexGeometry g = hex_geometry(p);
    const auto& n = cell::kCornerNeighbours[v];
    for (int c = 0; c < 8; ++c) {
      const bool neighbour = std::find(n.begin(), n.end(), c) != n.end();
      EXPECT_DOUBLE_EQ(g.corner_jacobian[c], c == v ? 4.0 : neighbour ? 2.0 : 1.0) << c;
      EXPECT_EQ(g.corner_sign[c], 1) << c;
    }
    EXPECT_NEAR(g.scaled_jacobian, 4 / std::pow(6.0, 1.5), 1e-15);
  }
}

// A frustum: the top face (z = 1) shrunk to half its size about its centre, vertices 4..7 at
// (0.25, 0.25, 1) ... (0.25, 0.75, 1). Worked by hand:
//   corners 0..3: two unit axis vectors and a slanted one (+-0.25, +-0.25, 1): determinant 1,
//             the slanted vector has length sqrt(1.125), normalised 1 / sqrt(1.125)
//   corners 4..7: two top edges of length 0.5 and the slanted edge down: determinant
//             0.5 * 0.5 * 1 = 0.25, normalised 0.25 / (0.25 sqrt(1.125)) = 1 / sqrt(1.125)
//   centre: axes (3,0,0), (0,3,0), (0,0,4) are orthogonal: 1
// so the scaled Jacobian is 1 / sqrt(1.125) = 2 sqrt(2) / 3 at every corner.
TEST(GeometricChecks, TaperedHex) {
  auto p = unit_cube();
  for (int v = 4; v < 8; ++v) p[v] = {0.25 + 0.5 * p[v].x, 0.25 + 0.5 * p[v].y, 1};
  const HexGeometry g = hex_geometry(p);
  const std::array<double, 8> expected{1, 1, 1, 1, 0.25, 0.25, 0.25, 0.25};
  for (int c = 0; c < 8; ++c) {
    EXPECT_DOUBLE_EQ(g.corner_jacobian[c], expected[c]) << c;
    EXPECT_EQ(g.corner_sign[c], 1) << c;
  }
  EXPECT_NEAR(g.scaled_jacobian, 2 * std::sqrt(2.0) / 3, 1e-15);
}

// The mirror image of the cube (x flipped) is inverted at all 8 corners.
TEST(GeometricChecks, MirroredCubeIsInverted) {
  auto p = unit_cube();
  for (Point3& q : p) q.x = -q.x;
  const HexGeometry g = hex_geometry(p);
  for (int c = 0; c < 8; ++c) {
    EXPECT_EQ(g.corner_jacobian[c], -1.0);
    EXPECT_EQ(g.corner_sign[c], -1);
  }
  EXPECT_DOUBLE_EQ(g.scaled_jacobian, -1.0);
  EXPECT_TRUE(g.inverted());
  EXPECT_FALSE(g.degenerate());
}

// Corners 0 and 1 at the same point: a zero-length edge. The corner tetrahedra at 0 and 1 are
// exactly flat (degenerate, not inverted), and by hexproof's definition a corner with a zero
// edge vector contributes 0 to the scaled Jacobian.
TEST(GeometricChecks, ZeroLengthEdge) {
  auto p = unit_cube();
  p[1] = p[0];
  const HexGeometry g = hex_geometry(p);
  EXPECT_EQ(g.corner_sign[0], 0);
  EXPECT_EQ(g.corner_sign[1], 0);
  EXPECT_TRUE(g.degenerate());
  EXPECT_FALSE(g.inverted());
  EXPECT_EQ(g.scaled_jacobian, 0.0);
}

// A cube of side S = 2^40 whose corner 0 is pushed onto the plane through its neighbours 1, 3,
// 4 (which are perturbed by up to 2^20 so that nothing cancels nicely): corner 0's tetrahedron
// is exactly flat -- the integer coordinates were chosen so that corner 0 is the exact centroid
// of the three -- yet the plain double determinant comes out at about -1.8e19, so a naive
// validator would call the hex inverted. The exact predicate says flat: degenerate.
std::array<Point3, 8> flat_corner_hex() {
  const double s = 1099511627776.0;  // 2^40
  return {Point3{366503620164.0, 366503394983.0, 366503627837.0},
          Point3{1099511098463.0, -112244.0, -789108.0},
          Point3{s, s, 0},
          Point3{615222.0, 1099510787192.0, -121292.0},
          Point3{-853193.0, -489999.0, 1099511793911.0},
          Point3{s, 0, s},
          Point3{s, s, s},
          Point3{0, s, s}};
}

// The same construction with corner 0 moved a little past that plane: exactly the tetrahedron
// is negative (determinant -17410217473360900716, found by exact search), while the plain double
// determinant is +3.7e19. A naive validator would call this hex fine.
std::array<Point3, 8> barely_inverted_hex() {
  const double s = 1099511627776.0;
  return {Point3{366503591267.0, 366503638676.0, 366503852743.0},
          Point3{1099510736468.0, -688088.0, 770265.0},
          Point3{s, s, 0},
          Point3{705365.0, 1099510872194.0, -39163.0},
          Point3{-668098.0, 731988.0, 1099510827127.0},
          Point3{s, 0, s},
          Point3{s, s, s},
          Point3{0, s, s}};
}

TEST(GeometricChecks, ExactlyFlatCornerWhereDoublesSayInverted) {
  const auto p = flat_corner_hex();
  // The trap: doubles get the sign wrong, exact integer arithmetic says 0.
  ASSERT_LT(naive_det(p[0], p[1], p[3], p[4]), 0.0);
  ASSERT_EQ(exact_sign_of_integers(p[0], p[1], p[3], p[4]), 0);
  const HexGeometry g = hex_geometry(p);
  EXPECT_EQ(g.corner_sign[0], 0);
  for (int c = 1; c < 8; ++c) EXPECT_EQ(g.corner_sign[c], 1) << c;
  EXPECT_TRUE(g.degenerate());
  EXPECT_FALSE(g.inverted());
  EXPECT_EQ(g.signed_corner_jacobian(0), 0.0);
  EXPECT_EQ(g.scaled_jacobian, 0.0);
}

TEST(GeometricChecks, BarelyInvertedCornerWhereDoublesSayFine) {
  const auto p = barely_inverted_hex();
  ASSERT_GT(naive_det(p[0], p[1], p[3], p[4]), 0.0);
  ASSERT_EQ(exact_sign_of_integers(p[0], p[1], p[3], p[4]), -1);
  for (int c = 1; c < 8; ++c) {
    const auto& n = cell::kCornerNeighbours[c];
    ASSERT_EQ(exact_sign_of_integers(p[c], p[n[0]], p[n[1]], p[n[2]]), 1) << c;
  }
  const HexGeometry g = hex_geometry(p);
  EXPECT_EQ(g.corner_sign[0], -1);
  EXPECT_TRUE(g.inverted());
  EXPECT_LT(g.signed_corner_jacobian(0), 0.0);
  EXPECT_LT(g.scaled_jacobian, 0.0);

  // And through validate(): the hex is reported inverted, nothing else.
  HexMesh m;
  for (const Point3& q : p) m.add_vertex(q.x, q.y, q.z);
  m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), Names{"inverted_hex"});
  EXPECT_EQ(r.quality.inverted, 1u);
  EXPECT_GT(r.quality.untangling_objective, 0.0);
}

TEST(GeometricChecks, DegenerateHexIsReportedThroughValidate) {
  const auto p = flat_corner_hex();
  HexMesh m;
  for (const Point3& q : p) m.add_vertex(q.x, q.y, q.z);
  m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), Names{"degenerate_hex"});
  EXPECT_EQ(r.quality.degenerate, 1u);
  EXPECT_EQ(r.quality.inverted, 0u);
  EXPECT_EQ(r.quality.untangling_objective, 0.0);
}

// Grid: every hex a unit cube, all in the top bin.
TEST(GeometricChecks, GridQualityAndHistogram) {
  const ValidationReport r = validate_mesh(make_grid(3, 2, 2));
  const QualityStats& q = r.quality;
  EXPECT_TRUE(q.computed);
  EXPECT_EQ(q.measured_hexes, 12u);
  EXPECT_DOUBLE_EQ(q.min_scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(q.mean_scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(q.max_scaled_jacobian, 1.0);
  EXPECT_EQ(q.min_corner_jacobian, 1.0);
  EXPECT_EQ(q.untangling_objective, 0.0);
  const std::vector<double> edges{-1, -0.5, 0, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0};
  EXPECT_EQ(q.histogram_edges, edges);
  ASSERT_EQ(q.histogram.size(), 9u);
  EXPECT_EQ(q.histogram.back(), 12u);
}

// One mirrored cube beside a normal one: f = 0.5 * sum(|a| - a) = 0.5 * 8 * 2 = 8.
TEST(GeometricChecks, UntanglingObjectiveAndFirstBin) {
  const HexMesh cube = testing::single_hex();
  HexMesh mirrored = testing::translated(cube, 3, 0, 0);
  for (std::size_t i = 0; i < mirrored.coords.size(); i += 3) mirrored.coords[i] = 6 - mirrored.coords[i];
  const HexMesh m = testing::glued(cube, mirrored, {});
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), Names{"inverted_hex"});
  EXPECT_EQ(check(r, "inverted_hex").examples, std::vector<std::uint64_t>{1});
  EXPECT_DOUBLE_EQ(r.quality.untangling_objective, 8.0);
  EXPECT_EQ(r.quality.min_corner_jacobian, -1.0);
  EXPECT_DOUBLE_EQ(r.quality.min_scaled_jacobian, -1.0);
  EXPECT_DOUBLE_EQ(r.quality.mean_scaled_jacobian, 0.0);
  EXPECT_EQ(r.quality.histogram.front(), 1u);
  EXPECT_EQ(r.quality.histogram.back(), 1u);
}

TEST(GeometricChecks, NonFiniteCoordinate) {
  HexMesh m = make_grid(2, 1, 1);
  m.coords[0] = std::numeric_limits<double>::quiet_NaN();  // vertex 0, used by hex 0 only
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), Names{"non_finite_coordinate"});
  EXPECT_EQ(check(r, "non_finite_coordinate").examples, std::vector<std::uint64_t>{0});
  EXPECT_EQ(r.quality.measured_hexes, 1u);
}

TEST(GeometricChecks, RingHexesArePositive) {
  const ValidationReport r = validate_mesh(testing::hex_ring(8));
  EXPECT_EQ(failed_checks(r), Names{});
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.5);
}

}  // namespace
}  // namespace hexproof
