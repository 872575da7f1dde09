// The corner signs of hex_geometry are decided by a floating-point filter first and by CGAL's
// exact orientation only when the filter cannot tell: on hexes whose corner is at, or within a
// few units in the last place of, the plane of its three neighbours, at scales from 2^-80 to
// 2^80, every sign must be CGAL's own.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdint>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "reference/mesh/reference_cell.h"
#include "validators/geometric_checks.h"

namespace hexproof {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int cgal_sign(const Point3& o, const Point3& a, const Point3& b, const Point3& c) {
  const CGAL::Orientation s = CGAL::orientation(Kernel::Point_3(o.x, o.y, o.z), Kernel::Point_3(a.x, a.y, a.z),
                                                Kernel::Point_3(b.x, b.y, b.z), Kernel::Point_3(c.x, c.y, c.z));
  return s == CGAL::POSITIVE ? 1 : s == CGAL::NEGATIVE ? -1 : 0;
}

void expect_cgal_signs(const std::array<Point3, 8>& p) {
  const validators::HexGeometry g = validators::hex_geometry(p);
  for (int c = 0; c < 8; ++c) {
    const auto& n = cell::kCornerNeighbours[c];
    RC_ASSERT(g.corner_sign[c] == cgal_sign(p[c], p[n[0]], p[n[1]], p[n[2]]));
  }
}

// Corner 0 at o with neighbours o + u, o + v and o + s u + t v + delta (e, e, e): large integer
// vectors (below 2^40, so every coordinate is exact), so corner 0 is exactly flat for delta 0 and
// barely off its plane otherwise, while the rounded determinant is off by far more than delta's
// share. The other corners complete the hex; everything is scaled by 2^scale (exact).
std::array<Point3, 8> near_flat_hex(const std::array<double, 9>& ouv, double s, double t, double delta, int scale) {
  const Point3 o{ouv[0], ouv[1], ouv[2]}, u{ouv[3], ouv[4], ouv[5]}, v{ouv[6], ouv[7], ouv[8]};
  auto at = [&](double i, double j, double k) {
    return Point3{o.x + i * u.x + j * v.x + k, o.y + i * u.y + j * v.y + k, o.z + i * u.z + j * v.z + k};
  };
  std::array<Point3, 8> p{at(0, 0, 0), at(1, 0, 0), at(1, 1, 0), at(0, 1, 0),
                          at(s, t, delta), at(s + 1, t, delta), at(s + 1, t + 1, delta), at(s, t + 1, delta)};
  for (Point3& q : p) q = {std::ldexp(q.x, scale), std::ldexp(q.y, scale), std::ldexp(q.z, scale)};
  return p;
}

RC_GTEST_PROP(CornerSign, FilterAgreesWithTheExactPredicateNearFlatCorners, ()) {
  std::array<double, 9> ouv{};
  for (double& x : ouv) x = static_cast<double>(*rc::gen::inRange<std::int64_t>(-(std::int64_t{1} << 38), std::int64_t{1} << 38));
  const double s = *rc::gen::inRange(-3, 4), t = *rc::gen::inRange(-3, 4), delta = *rc::gen::inRange(-2, 3);
  expect_cgal_signs(near_flat_hex(ouv, s, t, delta, *rc::gen::inRange(-80, 81)));
}

RC_GTEST_PROP(CornerSign, FilterAgreesWithTheExactPredicateOnJitteredHexes, ()) {
  std::array<Point3, 8> p{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  const int scale = *rc::gen::inRange(-80, 81);
  for (Point3& q : p) {
    // Jitter of up to a whole cell: some corners invert, some flatten.
    q.x += *rc::gen::inRange(-1000, 1001) / 1000.0;
    q.y += *rc::gen::inRange(-1000, 1001) / 1000.0;
    q.z += *rc::gen::inRange(-1000, 1001) / 1000.0;
    q = {std::ldexp(q.x, scale), std::ldexp(q.y, scale), std::ldexp(q.z, scale)};
  }
  expect_cgal_signs(p);
}

// Exactly flat corners (sign 0) must reach the exact predicate: the filter cannot prove them.
TEST(CornerSign, ExactlyFlatCornerIsZero) {
  std::array<Point3, 8> p{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  p[4] = {0.5, 0.5, 0};  // corner 0 and its neighbours 1, 3 and 4 now all lie in z = 0
  const validators::HexGeometry g = validators::hex_geometry(p);
  EXPECT_EQ(g.corner_sign[0], 0);
  EXPECT_EQ(cgal_sign(p[0], p[1], p[3], p[4]), 0);
}

}  // namespace
}  // namespace hexproof
