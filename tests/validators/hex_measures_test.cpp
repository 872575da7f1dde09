// The batched floating-point measures (hex_measures.h) against a hex-at-a-time transcription of
// the formulas as hex_geometry computed them before batching (session 10): the same bits for
// every corner Jacobian, sign and scaled Jacobian, wherever the hex sits in a batch.
#include "validators/hex_measures.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "reference/mesh/reference_cell.h"
#include "validators/geometric_checks.h"

namespace hexproof::validators {
namespace {

// --- The hex-at-a-time reference --------------------------------------------------------------

struct Vec {
  double x, y, z;
};

// Plain double arithmetic, one rounding per operation: `volatile` keeps the compiler from
// fusing products into adds (clang does by default), which would change the bits compared.
double det(const Vec& a, const Vec& b, const Vec& c) {
  volatile double p1 = b.y * c.z, p2 = b.z * c.y, p3 = b.x * c.z, p4 = b.z * c.x, p5 = b.x * c.y, p6 = b.y * c.x;
  volatile double t1 = a.x * (p1 - p2), t2 = a.y * (p3 - p4), t3 = a.z * (p5 - p6);
  volatile double s = t1 - t2;
  return s + t3;
}

bool normalise(Vec& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0) return false;
  v = {v.x / m, v.y / m, v.z / m};
  volatile double xx = v.x * v.x, yy = v.y * v.y, zz = v.z * v.z;
  volatile double sum = xx + yy;
  const double len = std::sqrt(sum + zz);
  v = {v.x / len, v.y / len, v.z / len};
  return true;
}

double unit_det(Vec a, Vec b, Vec c) {
  if (!normalise(a) || !normalise(b) || !normalise(c)) return 0;
  return det(a, b, c);
}

Vec minus(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

int filtered_sign(const Vec& a, const Vec& b, const Vec& d, double value) {
  constexpr double kEps = 0x1p-53;
  constexpr double kBound = (7.0 + 56.0 * kEps) * kEps;
  volatile double q1 = std::abs(b.y * d.z), q2 = std::abs(b.z * d.y), q3 = std::abs(b.x * d.z),
                  q4 = std::abs(b.z * d.x), q5 = std::abs(b.x * d.y), q6 = std::abs(b.y * d.x);
  volatile double r1 = std::abs(a.x) * (q1 + q2), r2 = std::abs(a.y) * (q3 + q4), r3 = std::abs(a.z) * (q5 + q6);
  volatile double r12 = r1 + r2;
  const double permanent = r12 + r3;
  if (!(permanent >= 1e-200)) return 2;
  const double bound = kBound * permanent;
  if (value > bound) return 1;
  if (value < -bound) return -1;
  return 2;
}

int exact_sign(const Point3& o, const Point3& a, const Point3& b, const Point3& c) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const CGAL::Orientation s =
      CGAL::orientation(K::Point_3(o.x, o.y, o.z), K::Point_3(a.x, a.y, a.z), K::Point_3(b.x, b.y, b.z), K::Point_3(c.x, c.y, c.z));
  return s == CGAL::POSITIVE ? 1 : s == CGAL::NEGATIVE ? -1 : 0;
}

// The reference's corner measures, as the batch reports them.
struct CornerReference {
  double jacobian, filtered_sign, unit_magnitude;
};

// p[n] - p[c] as the checks take it: the edge between c and n (first to second vertex of
// kEdgeVertices), negated when it points towards c. Equal to p[n] - p[c] but for the sign of a
// zero component (x - x is +0, so its negation is -0).
Vec from_corner(const std::array<Point3, 8>& p, int c, int n) {
  for (const auto& ev : cell::kEdgeVertices) {
    if (ev[0] == c && ev[1] == n) return minus(p[n], p[c]);
    if (ev[1] == c && ev[0] == n) {
      const Vec e = minus(p[c], p[n]);
      return {-e.x, -e.y, -e.z};
    }
  }
  return {0, 0, 0};
}

CornerReference corner_reference(const std::array<Point3, 8>& p, int c) {
  const auto& n = cell::kCornerNeighbours[c];
  const Vec a = from_corner(p, c, n[0]), b = from_corner(p, c, n[1]), d = from_corner(p, c, n[2]);
  CornerReference out{};
  out.jacobian = det(a, b, d);
  out.filtered_sign = filtered_sign(a, b, d, out.jacobian);
  out.unit_magnitude = std::abs(unit_det(a, b, d));
  return out;
}

// Principal axis d: the sum of its four edges (first to second vertex), in edge order, from 0.
Vec axis(const std::array<Point3, 8>& p, int d) {
  Vec s{0, 0, 0};
  for (int e = 4 * d; e < 4 * d + 4; ++e) {
    const Vec v = minus(p[cell::kEdgeVertices[e][1]], p[cell::kEdgeVertices[e][0]]);
    s = {s.x + v.x, s.y + v.y, s.z + v.z};
  }
  return s;
}

double centre_reference(const std::array<Point3, 8>& p) { return unit_det(axis(p, 0), axis(p, 1), axis(p, 2)); }

HexGeometry geometry_reference(const std::array<Point3, 8>& p) {
  HexGeometry g;
  double scaled = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const auto& n = cell::kCornerNeighbours[c];
    const CornerReference r = corner_reference(p, c);
    g.corner_jacobian[c] = r.jacobian;
    g.corner_sign[c] = r.filtered_sign != 2 ? static_cast<int>(r.filtered_sign) : exact_sign(p[c], p[n[0]], p[n[1]], p[n[2]]);
    scaled = std::min(scaled, g.corner_sign[c] * r.unit_magnitude);
  }
  g.scaled_jacobian = std::min(scaled, centre_reference(p));
  return g;
}

// --- Generated hexes ----------------------------------------------------------------------------

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// A unit cube jittered by up to `jitter` cells, scaled by 2^scale, then some corners moved onto
// others (zero edges) and some coordinates set to -0 (the sign of zero must carry through).
std::array<Point3, 8> generated_hex() {
  std::array<Point3, 8> p{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  const int jitter = *rc::gen::element(0, 1, 1000);
  const int scale = *rc::gen::inRange(-300, 300);
  for (Point3& q : p) {
    for (double* x : {&q.x, &q.y, &q.z}) {
      *x += *rc::gen::inRange(-jitter, jitter + 1) / 1000.0;
      *x = std::ldexp(*x, scale);
      if (*rc::gen::inRange(0, 8) == 0) *x = -0.0 * *x;
    }
  }
  const auto collapsed = *rc::gen::container<std::vector<std::pair<int, int>>>(
      rc::gen::pair(rc::gen::inRange(0, 8), rc::gen::inRange(0, 8)));
  for (std::size_t i = 0; i < collapsed.size() && i < 2; ++i) p[collapsed[i].first] = p[collapsed[i].second];
  return p;
}

void load(const std::array<Point3, 8>& p, std::size_t lane, detail::HexBatch<detail::kHexLanes>& batch) {
  for (int c = 0; c < 8; ++c) {
    batch.x[c][lane] = p[c].x;
    batch.y[c][lane] = p[c].y;
    batch.z[c][lane] = p[c].z;
  }
}

void expect_lane_matches(const std::array<Point3, 8>& p, const detail::HexBatchMeasures<detail::kHexLanes>& m,
                         std::size_t lane) {
  for (int c = 0; c < 8; ++c) {
    const CornerReference r = corner_reference(p, c);
    RC_ASSERT(bits(m.corner_jacobian[c][lane]) == bits(r.jacobian));
    RC_ASSERT(m.filtered_sign[c][lane] == r.filtered_sign);
    RC_ASSERT(bits(m.unit_magnitude[c][lane]) == bits(r.unit_magnitude));
  }
  RC_ASSERT(bits(m.centre[lane]) == bits(centre_reference(p)));
}

RC_GTEST_PROP(HexMeasures, EveryLaneMatchesTheHexAtATimeFormulas, ()) {
  detail::HexBatch<detail::kHexLanes> batch;
  std::array<std::array<Point3, 8>, detail::kHexLanes> hexes;
  for (std::size_t l = 0; l < detail::kHexLanes; ++l) {
    hexes[l] = generated_hex();
    load(hexes[l], l, batch);
  }
  detail::HexBatchMeasures<detail::kHexLanes> m;
  detail::measure_hex_batch(batch, m);
  for (std::size_t l = 0; l < detail::kHexLanes; ++l) expect_lane_matches(hexes[l], m, l);
}

RC_GTEST_PROP(HexMeasures, HexGeometryMatchesTheHexAtATimeReference, ()) {
  const std::array<Point3, 8> p = generated_hex();
  const HexGeometry got = hex_geometry(p), want = geometry_reference(p);
  for (int c = 0; c < 8; ++c) {
    RC_ASSERT(bits(got.corner_jacobian[c]) == bits(want.corner_jacobian[c]));
    RC_ASSERT(got.corner_sign[c] == want.corner_sign[c]);
  }
  RC_ASSERT(bits(got.scaled_jacobian) == bits(want.scaled_jacobian));
}

// Differences that overflow (coordinates near +-DBL_MAX), a hex collapsed to a point, and the
// unit cube: the batch keeps the reference's infinities, zeros and NaN-free answers.
TEST(HexMeasures, ExtremeHexesMatchTheReference) {
  const double big = std::numeric_limits<double>::max();
  std::array<Point3, 8> huge{{{-big, -big, -big}, {big, -big, -big}, {big, big, -big}, {-big, big, -big},
                              {-big, -big, big}, {big, -big, big}, {big, big, big}, {-big, big, big}}};
  std::array<Point3, 8> point{};
  std::array<Point3, 8> cube{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  for (const auto& p : {huge, point, cube}) {
    const HexGeometry got = hex_geometry(p), want = geometry_reference(p);
    for (int c = 0; c < 8; ++c) {
      EXPECT_EQ(bits(got.corner_jacobian[c]), bits(want.corner_jacobian[c])) << c;
      EXPECT_EQ(got.corner_sign[c], want.corner_sign[c]) << c;
    }
    EXPECT_EQ(bits(got.scaled_jacobian), bits(want.scaled_jacobian));
  }
  EXPECT_EQ(hex_geometry(cube).scaled_jacobian, 1.0);
  EXPECT_EQ(hex_geometry(point).scaled_jacobian, 0.0);
}

}  // namespace
}  // namespace hexproof::validators
