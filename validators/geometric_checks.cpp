#include "validators/geometric_checks.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "reference/mesh/reference_cell.h"

namespace hexproof::validators {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Vec {
  double x, y, z;
};

Vec operator-(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

double det(const Vec& a, const Vec& b, const Vec& c) {
  return a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
}

// Scales v to unit length; false when v is the zero vector. Dividing by the largest component
// first keeps tiny or huge edges from underflowing or overflowing the squared length.
bool normalise(Vec& v) {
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

// The 12 edge vectors of a hex (first to second vertex of cell::kEdgeVertices), normalised
// once: each edge meets two corners, and normalise(-d) is exactly -normalise(d) (abs, division
// and the square root treat both signs alike), so a corner takes its unit edges from here.
struct UnitEdges {
  std::array<Vec, 12> unit{};
  std::array<bool, 12> nonzero{};
  // Local edge between corner c and its k-th neighbour, and whether it points away from c.
  static constexpr std::array<std::array<std::uint8_t, 3>, 8> kEdge = [] {
    std::array<std::array<std::uint8_t, 3>, 8> t{};
    for (int c = 0; c < 8; ++c) {
      for (int k = 0; k < 3; ++k) {
        for (int e = 0; e < 12; ++e) {
          const auto& ev = cell::kEdgeVertices[e];
          const int n = cell::kCornerNeighbours[c][k];
          if ((ev[0] == c && ev[1] == n) || (ev[1] == c && ev[0] == n)) t[c][k] = static_cast<std::uint8_t>(e);
        }
      }
    }
    return t;
  }();

  explicit UnitEdges(const std::array<Point3, 8>& p) {
    for (int e = 0; e < 12; ++e) {
      unit[e] = p[cell::kEdgeVertices[e][1]] - p[cell::kEdgeVertices[e][0]];
      nonzero[e] = normalise(unit[e]);
    }
  }
  // normalise(p[n] - p[c]) for the k-th neighbour n of corner c; false when that edge is zero.
  bool at(int c, int k, Vec& out) const {
    const int e = kEdge[c][k];
    const Vec& u = unit[e];
    out = cell::kEdgeVertices[e][0] == c ? u : Vec{-u.x, -u.y, -u.z};
    return nonzero[e];
  }
  // unit_det(p[n0] - p[c], p[n1] - p[c], p[n2] - p[c]) without normalising again.
  double corner_unit_det(int c) const {
    Vec a{}, b{}, d{};
    if (!at(c, 0, a) || !at(c, 1, b) || !at(c, 2, d)) return 0;
    return det(a, b, d);
  }
};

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
  const UnitEdges edges(p);
  for (int c = 0; c < 8; ++c) {
    const auto& n = cell::kCornerNeighbours[c];
    const Vec a = p[n[0]] - p[c], b = p[n[1]] - p[c], d = p[n[2]] - p[c];
    g.corner_jacobian[c] = det(a, b, d);
    g.corner_sign[c] = exact_sign(p[c], p[n[0]], p[n[1]], p[n[2]]);
    // The normalised determinant has the sign of the plain one in exact arithmetic; take the
    // exact sign so that rounding cannot turn an inverted corner into a positive value.
    const double u = std::abs(edges.corner_unit_det(c));
    scaled = std::min(scaled, g.corner_sign[c] * u);
  }
  // Centre: the three principal axes, each the sum of the four edges of one direction.
  auto axis = [&](int direction) {
    Vec s{0, 0, 0};
    for (int e = 4 * direction; e < 4 * direction + 4; ++e) {
      const Vec d = p[cell::kEdgeVertices[e][1]] - p[cell::kEdgeVertices[e][0]];
      s = {s.x + d.x, s.y + d.y, s.z + d.z};
    }
    return s;
  };
  scaled = std::min(scaled, unit_det(axis(0), axis(1), axis(2)));
  g.scaled_jacobian = scaled;
  return g;
}

std::span<const double> scaled_jacobian_bin_edges() { return kBinEdges; }

void add_geometric_checks(const HexMesh& mesh, ValidationReport& report) {
  CheckResult non_finite =
      CheckResult::make("non_finite_coordinate", "vertex",
                        "A vertex used by a hex has an infinite or NaN coordinate; its hexes get no geometry.");
  CheckResult inverted = CheckResult::make("inverted_hex", "hex",
                                           "A corner tetrahedron of the hex is negatively oriented (exact predicate).");
  CheckResult degenerate = CheckResult::make(
      "degenerate_hex", "hex", "No corner tetrahedron is negative but one is exactly flat (exact predicate).");

  // Per vertex: 0 finite, 1 non-finite, 2 non-finite and used by a hex (reported).
  std::vector<std::uint8_t> bad_vertex(mesh.vertex_count(), 0);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    bad_vertex[v] = finite(mesh.point(VertexId(static_cast<std::uint32_t>(v)))) ? 0 : 1;
  }

  // Hexes touching a non-finite vertex get no geometry; mark those vertices first, so the
  // parallel pass below only reads shared data.
  std::vector<std::uint8_t> skip_hex(mesh.hex_count(), 0);
  if (std::find(bad_vertex.begin(), bad_vertex.end(), 1) != bad_vertex.end()) {
    for (std::size_t h = 0; h < mesh.hex_count(); ++h) {
      for (std::uint32_t v : mesh.hex(HexId(static_cast<std::uint32_t>(h)))) {
        if (bad_vertex[v]) {
          skip_hex[h] = 1;
          bad_vertex[v] = 2;
        }
      }
    }
  }

  // Fixed blocks of hexes measured in parallel (TBB), merged in block order: the same numbers
  // whatever the thread count.
  struct Partial {
    double min_sj = std::numeric_limits<double>::infinity(), max_sj = -std::numeric_limits<double>::infinity();
    double sum_sj = 0, min_corner = std::numeric_limits<double>::infinity(), untangling = 0;
    std::uint64_t measured = 0;
    std::vector<std::uint64_t> histogram, inverted, degenerate;
  };
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (mesh.hex_count() + kBlock - 1) / kBlock;
  std::vector<Partial> partial(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    Partial& p = partial[b];
    p.histogram.assign(kBinEdges.size() - 1, 0);
    const std::size_t end = std::min(mesh.hex_count(), (b + 1) * kBlock);
    for (std::size_t h = b * kBlock; h < end; ++h) {
      if (skip_hex[h]) continue;
      const HexGeometry g = hex_geometry(hex_points(mesh, HexId(static_cast<std::uint32_t>(h))));
      if (g.inverted()) p.inverted.push_back(h);
      if (g.degenerate()) p.degenerate.push_back(h);
      for (int c = 0; c < 8; ++c) {
        const double a = g.signed_corner_jacobian(c);
        p.min_corner = std::min(p.min_corner, a);
        p.untangling += 0.5 * (std::abs(a) - a);
      }
      const double sj = g.scaled_jacobian;
      p.min_sj = std::min(p.min_sj, sj);
      p.max_sj = std::max(p.max_sj, sj);
      p.sum_sj += sj;
      ++p.measured;
      const auto bin = std::upper_bound(kBinEdges.begin(), kBinEdges.end(), sj) - kBinEdges.begin() - 1;
      ++p.histogram[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(bin, 0, kBinEdges.size() - 2))];
    }
  });

  QualityStats& q = report.quality;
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
  for (std::size_t v = 0; v < bad_vertex.size(); ++v) {
    if (bad_vertex[v] == 2) non_finite.add(v);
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
  report.checks.push_back(std::move(non_finite));
  report.checks.push_back(std::move(inverted));
  report.checks.push_back(std::move(degenerate));
}

}  // namespace hexproof::validators
