#include "validators/hex_measures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "reference/mesh/reference_cell.h"

// Built with -fno-rounding-math -fno-math-errno -fno-trapping-math -ffp-contract=off
// (validators/CMakeLists.txt): CGAL's -frounding-math, errno-setting std::sqrt and comparisons
// that may trap each keep GCC from vectorising these loops. None changes a bit here: this file
// runs in the default rounding mode (CGAL restores it after each filtered predicate, and none is
// running around a call here), std::sqrt is correctly rounded either way, nothing reads errno or
// the exception flags and nothing enables traps; and no product is fused into an add.

namespace hexproof::validators::detail {
namespace {

using Lane = std::size_t;

// All three non-zero, without branches (the lanes' loops stay vectorised): the comparisons as
// integers, since clang warns on & of booleans.
inline bool all_nonzero(double a, double b, double c) {
  return (static_cast<int>(a != 0) & static_cast<int>(b != 0) & static_cast<int>(c != 0)) != 0;
}

// The vectors of a hex: its 12 edges (first to second vertex of cell::kEdgeVertices), then its
// 3 principal axes (the sum of the four edges of a direction, in edge order).
constexpr int kVectors = 15, kFirstAxis = 12;
template <std::size_t N>
struct Vectors {
  std::array<Lanes<N>, kVectors> x, y, z;
};

// Local edge between corner c and its k-th neighbour, and whether it points away from c: then
// the corner takes the edge as p[n] - p[c], otherwise its negation (the same value, but for the
// sign of a zero component: x - x is +0, its negation -0; the checks have taken it so since
// session 9, and the bits must not change).
struct CornerEdge {
  int edge;
  bool outward;
};
constexpr std::array<std::array<CornerEdge, 3>, 8> kCornerEdges = [] {
  std::array<std::array<CornerEdge, 3>, 8> t{};
  for (int c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k) {
      for (int e = 0; e < 12; ++e) {
        const auto& ev = cell::kEdgeVertices[e];
        const int n = cell::kCornerNeighbours[c][k];
        if ((ev[0] == c && ev[1] == n) || (ev[1] == c && ev[0] == n)) t[c][k] = {e, ev[0] == c};
      }
    }
  }
  return t;
}();

// c = b - a, lane by lane.
template <std::size_t N>
void difference(const Lanes<N>& b, const Lanes<N>& a, Lanes<N>& c) {
  for (Lane l = 0; l < N; ++l) c[l] = b[l] - a[l];
}

template <std::size_t N>
void edges_and_axes(const HexBatch<N>& in, Vectors<N>& raw) {
  for (int e = 0; e < 12; ++e) {
    const int a = cell::kEdgeVertices[e][0], b = cell::kEdgeVertices[e][1];
    difference(in.x[b], in.x[a], raw.x[e]);
    difference(in.y[b], in.y[a], raw.y[e]);
    difference(in.z[b], in.z[a], raw.z[e]);
  }
  // 0 + e is not e for e = -0: each sum starts from 0, as a hex at a time does.
  for (auto* coordinate : {&raw.x, &raw.y, &raw.z}) {
    for (int d = 0; d < 3; ++d) {
      const Lanes<N> &e0 = (*coordinate)[4 * d], &e1 = (*coordinate)[4 * d + 1], &e2 = (*coordinate)[4 * d + 2],
                  &e3 = (*coordinate)[4 * d + 3];
      Lanes<N>& s = (*coordinate)[kFirstAxis + d];
      for (Lane l = 0; l < N; ++l) s[l] = (((0.0 + e0[l]) + e1[l]) + e2[l]) + e3[l];
    }
  }
}

// Each vector scaled to unit length, and its largest absolute component (0: the zero vector,
// whose unit lanes are then NaN and never read). Dividing by that component first keeps tiny or
// huge vectors from underflowing or overflowing the squared length.
template <std::size_t N>
void normalise(const Vectors<N>& raw, Vectors<N>& unit, std::array<Lanes<N>, kVectors>& largest) {
  for (int v = 0; v < kVectors; ++v) {
    for (Lane l = 0; l < N; ++l) {
      const double m = std::max(std::max(std::abs(raw.x[v][l]), std::abs(raw.y[v][l])), std::abs(raw.z[v][l]));
      largest[v][l] = m;
      const double x = raw.x[v][l] / m, y = raw.y[v][l] / m, z = raw.z[v][l] / m;
      const double len = std::sqrt(x * x + y * y + z * z);
      unit.x[v][l] = x / len;
      unit.y[v][l] = y / len;
      unit.z[v][l] = z / len;
    }
  }
}

[[gnu::always_inline]] inline double det(double ax, double ay, double az, double bx, double by, double bz, double cx,
                                         double cy, double cz) {
  return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
}

// The sign of `value` = det(a, b, d) when Shewchuk's forward error bound for orient3d,
// (7 + 56 eps) eps times the permanent (eps = 2^-53), proves it, else kUndecidedSign. The bound
// covers this formula on rounded differences of points, their rounding included; a permanent
// below 1e-200 may hide underflow, and NaN or infinity fail both tests.
[[gnu::always_inline]] inline double filtered_sign(double ax, double ay, double az, double bx, double by, double bz,
                                                   double dx, double dy, double dz, double value) {
  constexpr double kEps = 0x1p-53;
  constexpr double kBound = (7.0 + 56.0 * kEps) * kEps;
  const double permanent = std::abs(ax) * (std::abs(by * dz) + std::abs(bz * dy)) +
                           std::abs(ay) * (std::abs(bx * dz) + std::abs(bz * dx)) +
                           std::abs(az) * (std::abs(bx * dy) + std::abs(by * dx));
  const double bound = kBound * permanent;
  // Every comparison made in every lane (no short cuts), so that the loop has no branches.
  const bool above = value > bound, below = value < -bound, tiny = !(permanent >= 1e-200);
  const double sign = above ? 1.0 : below ? -1.0 : kUndecidedSign;
  return tiny ? kUndecidedSign : sign;
}

// p[n] - p[c] for the k-th neighbour of corner C, lane l: an edge or its exact negation.
template <int C, int K, std::size_t N>
[[gnu::always_inline]] inline double from_corner(const std::array<Lanes<N>, kVectors>& raw, Lane l) {
  constexpr CornerEdge ce = kCornerEdges[C][K];
  if constexpr (ce.outward) {
    return raw[ce.edge][l];
  } else {
    return -raw[ce.edge][l];
  }
}

template <int C, std::size_t N>
void measure_corner(const Vectors<N>& raw, const Vectors<N>& unit, const std::array<Lanes<N>, kVectors>& largest,
                    HexBatchMeasures<N>& out) {
  constexpr auto ce = kCornerEdges[C];
  for (Lane l = 0; l < N; ++l) {
    const double ax = from_corner<C, 0, N>(raw.x, l), ay = from_corner<C, 0, N>(raw.y, l), az = from_corner<C, 0, N>(raw.z, l);
    const double bx = from_corner<C, 1, N>(raw.x, l), by = from_corner<C, 1, N>(raw.y, l), bz = from_corner<C, 1, N>(raw.z, l);
    const double dx = from_corner<C, 2, N>(raw.x, l), dy = from_corner<C, 2, N>(raw.y, l), dz = from_corner<C, 2, N>(raw.z, l);
    const double value = det(ax, ay, az, bx, by, bz, dx, dy, dz);
    out.corner_jacobian[C][l] = value;
    out.filtered_sign[C][l] = filtered_sign(ax, ay, az, bx, by, bz, dx, dy, dz, value);
    // Negating an argument negates the determinant exactly (IEEE rounding is symmetric), so the
    // edges' own directions give the magnitude of the unit determinant at the corner.
    const int e0 = ce[0].edge, e1 = ce[1].edge, e2 = ce[2].edge;
    const double u = det(unit.x[e0][l], unit.y[e0][l], unit.z[e0][l], unit.x[e1][l], unit.y[e1][l], unit.z[e1][l],
                         unit.x[e2][l], unit.y[e2][l], unit.z[e2][l]);
    const bool nonzero = all_nonzero(largest[e0][l], largest[e1][l], largest[e2][l]);
    out.unit_magnitude[C][l] = nonzero ? std::abs(u) : 0.0;
  }
}

template <std::size_t N>
void measure_centre(const Vectors<N>& unit, const std::array<Lanes<N>, kVectors>& largest, HexBatchMeasures<N>& out) {
  constexpr int a = kFirstAxis, b = kFirstAxis + 1, c = kFirstAxis + 2;
  for (Lane l = 0; l < N; ++l) {
    const double u = det(unit.x[a][l], unit.y[a][l], unit.z[a][l], unit.x[b][l], unit.y[b][l], unit.z[b][l],
                         unit.x[c][l], unit.y[c][l], unit.z[c][l]);
    const bool nonzero = all_nonzero(largest[a][l], largest[b][l], largest[c][l]);
    out.centre[l] = nonzero ? u : 0.0;
  }
}

}  // namespace

template <std::size_t N>
void measure_hex_batch(const HexBatch<N>& in, HexBatchMeasures<N>& out) {
  Vectors<N> raw, unit;
  std::array<Lanes<N>, kVectors> largest;
  edges_and_axes(in, raw);
  normalise(raw, unit, largest);
  [&]<int... C>(std::integer_sequence<int, C...>) {
    (measure_corner<C>(raw, unit, largest, out), ...);
  }(std::make_integer_sequence<int, 8>{});
  measure_centre(unit, largest, out);
}

template void measure_hex_batch<kHexLanes>(const HexBatch<kHexLanes>&, HexBatchMeasures<kHexLanes>&);
template void measure_hex_batch<2>(const HexBatch<2>&, HexBatchMeasures<2>&);

}  // namespace hexproof::validators::detail
