#include "validators/geometric_checks.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>
#include <limits>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "reference/mesh/reference_cell.h"

namespace hexproof::validators {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// The per-hex helpers are forced inline: GCC otherwise keeps normalise as a call, 15 per hex.
#if defined(__GNUC__)
#define HEXPROOF_GEOMETRY_INLINE [[gnu::always_inline]] inline
#else
#define HEXPROOF_GEOMETRY_INLINE inline
#endif

struct Vec {
  double x, y, z;
};

Vec operator-(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

double det(const Vec& a, const Vec& b, const Vec& c) {
  return a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
}

// Scales v to unit length; false when v is the zero vector. Dividing by the largest component
// first keeps tiny or huge edges from underflowing or overflowing the squared length.
HEXPROOF_GEOMETRY_INLINE bool normalise(Vec& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0) return false;
  v = {v.x / m, v.y / m, v.z / m};
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  v = {v.x / len, v.y / len, v.z / len};
  return true;
}

// Determinant of the three vectors after normalisation; 0 when one of them is zero.
double unit_det(Vec a, Vec b, Vec c) {
  if (!normalise(a) || !normalise(b) || !normalise(c)) return 0;
  return det(a, b, c);
}

// The 12 edge vectors of a hex (first to second vertex of cell::kEdgeVertices), as differences
// and normalised once. Each edge meets two corners: p[n] - p[c] is exactly +-edge (a - b is
// exactly -(b - a) in IEEE arithmetic), so a corner takes its vectors from here with a sign.
struct HexEdges {
  std::array<Vec, 12> raw{};
  std::array<Vec, 12> unit{};
  std::array<bool, 12> nonzero{};
  // Local edge between corner c and its k-th neighbour, and whether it points away from c.
  struct CornerEdge {
    std::uint8_t edge;
    bool outward;
  };
  static constexpr std::array<std::array<CornerEdge, 3>, 8> kEdge = [] {
    std::array<std::array<CornerEdge, 3>, 8> t{};
    for (int c = 0; c < 8; ++c) {
      for (int k = 0; k < 3; ++k) {
        for (int e = 0; e < 12; ++e) {
          const auto& ev = cell::kEdgeVertices[e];
          const int n = cell::kCornerNeighbours[c][k];
          if ((ev[0] == c && ev[1] == n) || (ev[1] == c && ev[0] == n)) t[c][k] = {static_cast<std::uint8_t>(e), ev[0] == c};
        }
      }
    }
    return t;
  }();

  explicit HexEdges(const std::array<Point3, 8>& p) {
    for (int e = 0; e < 12; ++e) {
      raw[e] = p[cell::kEdgeVertices[e][1]] - p[cell::kEdgeVertices[e][0]];
      unit[e] = raw[e];
      nonzero[e] = normalise(unit[e]);
    }
  }
  // p[n] - p[c] for the k-th neighbour n of corner c, bit for bit.
  Vec from_corner(int c, int k) const {
    const CornerEdge ce = kEdge[c][k];
    const Vec& d = raw[ce.edge];
    return ce.outward ? d : Vec{-d.x, -d.y, -d.z};
  }
  // |unit_det(p[n0] - p[c], p[n1] - p[c], p[n2] - p[c])| without normalising again: negating
  // one argument negates the determinant exactly (IEEE rounding is symmetric), so the edges'
  // own directions give the same magnitude.
  double corner_unit_det_magnitude(int c) const {
    const auto& ce = kEdge[c];
    if (!nonzero[ce[0].edge] || !nonzero[ce[1].edge] || !nonzero[ce[2].edge]) return 0;
    return std::abs(det(unit[ce[0].edge], unit[ce[1].edge], unit[ce[2].edge]));
  }
  // Principal axis of a direction: the sum of its four edges, in edge order.
  Vec axis(int direction) const {
    Vec s{0, 0, 0};
    for (int e = 4 * direction; e < 4 * direction + 4; ++e) s = {s.x + raw[e].x, s.y + raw[e].y, s.z + raw[e].z};
    return s;
  }
};

// The sign of det(a, b, d) when the floating-point value `value` = det(a, b, d) (the formula of
// det above, on vectors that are rounded differences of points) decides it, else 2. Shewchuk's
// forward error bound for orient3d, (7 + 56 eps) eps times the permanent (eps = 2^-53), covers
// this formula, the differences' own rounding included; a permanent below 1e-200 may hide
// underflow, and NaN or infinity fail both tests, so those go to the exact predicate.
int filtered_sign(const Vec& a, const Vec& b, const Vec& d, double value) {
  constexpr double kEps = 0x1p-53;
  constexpr double kBound = (7.0 + 56.0 * kEps) * kEps;
  const double permanent = std::abs(a.x) * (std::abs(b.y * d.z) + std::abs(b.z * d.y)) +
                           std::abs(a.y) * (std::abs(b.x * d.z) + std::abs(b.z * d.x)) +
                           std::abs(a.z) * (std::abs(b.x * d.y) + std::abs(b.y * d.x));
  if (!(permanent >= 1e-200)) return 2;
  const double bound = kBound * permanent;
  if (value > bound) return 1;
  if (value < -bound) return -1;
  return 2;
}

int exact_sign(const Point3& o, const Point3& a, const Point3& b, const Point3& c) {
  const CGAL::Orientation s = CGAL::orientation(Kernel::Point_3(o.x, o.y, o.z), Kernel::Point_3(a.x, a.y, a.z),
                                                Kernel::Point_3(b.x, b.y, b.z), Kernel::Point_3(c.x, c.y, c.z));
  return s == CGAL::POSITIVE ? 1 : s == CGAL::NEGATIVE ? -1 : 0;
}

constexpr std::array<double, 10> kBinEdges{-1.0, -0.5, 0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0};

bool finite(const Point3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

bool HexGeometry::inverted() const {
  return std::any_of(corner_sign.begin(), corner_sign.end(), [](int s) { return s < 0; });
}

bool HexGeometry::degenerate() const {
  return !inverted() && std::any_of(corner_sign.begin(), corner_sign.end(), [](int s) { return s == 0; });
}

double HexGeometry::signed_corner_jacobian(int corner) const {
  return corner_sign[corner] == 0 ? 0.0 : corner_sign[corner] * std::abs(corner_jacobian[corner]);
}

std::array<Point3, 8> hex_points(const HexMesh& mesh, HexId h) {
  std::array<Point3, 8> p;
  const auto hv = mesh.hex(h);
  for (int i = 0; i < 8; ++i) p[i] = mesh.point(VertexId(hv[i]));
  return p;
}

HexGeometry hex_geometry(const std::array<Point3, 8>& p) {
  HexGeometry g;
  double scaled = std::numeric_limits<double>::infinity();
  const HexEdges edges(p);
  for (int c = 0; c < 8; ++c) {
    const auto& n = cell::kCornerNeighbours[c];
    const Vec a = edges.from_corner(c, 0), b = edges.from_corner(c, 1), d = edges.from_corner(c, 2);
    g.corner_jacobian[c] = det(a, b, d);
    const int sign = filtered_sign(a, b, d, g.corner_jacobian[c]);
    g.corner_sign[c] = sign != 2 ? sign : exact_sign(p[c], p[n[0]], p[n[1]], p[n[2]]);
    // The normalised determinant has the sign of the plain one in exact arithmetic; take the
    // exact sign so that rounding cannot turn an inverted corner into a positive value.
    scaled = std::min(scaled, g.corner_sign[c] * edges.corner_unit_det_magnitude(c));
  }
  // Centre: the three principal axes.
  scaled = std::min(scaled, unit_det(edges.axis(0), edges.axis(1), edges.axis(2)));
  g.scaled_jacobian = scaled;
  return g;
}

std::span<const double> scaled_jacobian_bin_edges() { return kBinEdges; }

namespace {

// Per vertex: 0 finite, 1 non-finite, 2 non-finite and used by a hex (reported); per hex:
// whether it touches a non-finite vertex (and so gets no geometry).
struct NonFinite {
  std::vector<std::uint8_t> vertex, skip_hex;
};

// Marks the non-finite vertices and their hexes first, so the parallel pass only reads shared data.
NonFinite mark_non_finite(const HexMesh& mesh) {
  NonFinite out;
  out.vertex.assign(mesh.vertex_count(), 0);
  for (VertexId v : mesh.vertices()) out.vertex[v.value] = finite(mesh.point(v)) ? 0 : 1;
  out.skip_hex.assign(mesh.hex_count(), 0);
  if (std::find(out.vertex.begin(), out.vertex.end(), 1) == out.vertex.end()) return out;
  for (HexId h : mesh.hexes()) {
    for (std::uint32_t v : mesh.hex(h)) {
      if (out.vertex[v]) {
        out.skip_hex[h.value] = 1;
        out.vertex[v] = 2;
      }
    }
  }
  return out;
}

// The measures of one block of hexes.
struct Partial {
  double min_sj = std::numeric_limits<double>::infinity(), max_sj = -std::numeric_limits<double>::infinity();
  double sum_sj = 0, min_corner = std::numeric_limits<double>::infinity(), untangling = 0;
  std::uint64_t measured = 0;
  std::array<std::uint64_t, kBinEdges.size() - 1> histogram{};
  std::vector<std::uint64_t> inverted, degenerate;

  void add(std::uint64_t h, const HexGeometry& g) {
    if (g.inverted()) inverted.push_back(h);
    if (g.degenerate()) degenerate.push_back(h);
    for (int c = 0; c < 8; ++c) {
      const double a = g.signed_corner_jacobian(c);
      min_corner = std::min(min_corner, a);
      untangling += 0.5 * (std::abs(a) - a);
    }
    const double sj = g.scaled_jacobian;
    min_sj = std::min(min_sj, sj);
    max_sj = std::max(max_sj, sj);
    sum_sj += sj;
    ++measured;
    const auto bin = std::upper_bound(kBinEdges.begin(), kBinEdges.end(), sj) - kBinEdges.begin() - 1;
    ++histogram[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(bin, 0, kBinEdges.size() - 2))];
  }
};

// Fixed blocks of hexes measured in parallel (TBB), to be merged in block order: the same
// numbers whatever the thread count.
std::vector<Partial> measure_blocks(const HexMesh& mesh, const std::vector<std::uint8_t>& skip_hex) {
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (mesh.hex_count() + kBlock - 1) / kBlock;
  std::vector<Partial> partial(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    const std::size_t end = std::min(mesh.hex_count(), (b + 1) * kBlock);
    for (std::size_t h = b * kBlock; h < end; ++h) {
      if (!skip_hex[h]) partial[b].add(h, hex_geometry(hex_points(mesh, HexId(static_cast<std::uint32_t>(h)))));
    }
  });
  return partial;
}

// The blocks' measures in block order into the report's statistics and the two hex checks.
void merge_blocks(const std::vector<Partial>& partial, QualityStats& q, CheckResult& inverted, CheckResult& degenerate) {
  q = QualityStats{};
  q.histogram_edges.assign(kBinEdges.begin(), kBinEdges.end());
  q.histogram.assign(kBinEdges.size() - 1, 0);
  double min_sj = std::numeric_limits<double>::infinity(), max_sj = -min_sj, sum_sj = 0;
  double min_corner = std::numeric_limits<double>::infinity();
  std::uint64_t measured = 0;
  for (const Partial& p : partial) {
    min_sj = std::min(min_sj, p.min_sj);
    max_sj = std::max(max_sj, p.max_sj);
    sum_sj += p.sum_sj;
    min_corner = std::min(min_corner, p.min_corner);
    q.untangling_objective += p.untangling;
    measured += p.measured;
    for (std::size_t i = 0; i < p.histogram.size(); ++i) q.histogram[i] += p.histogram[i];
    for (std::uint64_t h : p.inverted) inverted.add(h);
    for (std::uint64_t h : p.degenerate) degenerate.add(h);
  }
  if (measured > 0) {
    q.min_scaled_jacobian = min_sj;
    q.max_scaled_jacobian = max_sj;
    q.mean_scaled_jacobian = sum_sj / static_cast<double>(measured);
    q.min_corner_jacobian = min_corner;
  }
  q.inverted = inverted.count;
  q.degenerate = degenerate.count;
  q.measured_hexes = measured;
  q.computed = true;
}

}  // namespace

void add_geometric_checks(const HexMesh& mesh, ValidationReport& report) {
  CheckResult non_finite =
      CheckResult::make("non_finite_coordinate", "vertex",
                        "A vertex used by a hex has an infinite or NaN coordinate; its hexes get no geometry.");
  CheckResult inverted = CheckResult::make("inverted_hex", "hex",
                                           "A corner tetrahedron of the hex is negatively oriented (exact predicate).");
  CheckResult degenerate = CheckResult::make(
      "degenerate_hex", "hex", "No corner tetrahedron is negative but one is exactly flat (exact predicate).");
  const NonFinite bad = mark_non_finite(mesh);
  merge_blocks(measure_blocks(mesh, bad.skip_hex), report.quality, inverted, degenerate);
  for (std::size_t v = 0; v < bad.vertex.size(); ++v) {
    if (bad.vertex[v] == 2) non_finite.add(v);
  }
  report.checks.push_back(std::move(non_finite));
  report.checks.push_back(std::move(inverted));
  report.checks.push_back(std::move(degenerate));
}

}  // namespace hexproof::validators
