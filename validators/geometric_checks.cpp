#include "validators/geometric_checks.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>
#include <limits>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "reference/mesh/reference_cell.h"
#include "validators/hex_measures.h"

namespace hexproof::validators {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int exact_sign(const Point3& o, const Point3& a, const Point3& b, const Point3& c) {
  const CGAL::Orientation s = CGAL::orientation(Kernel::Point_3(o.x, o.y, o.z), Kernel::Point_3(a.x, a.y, a.z),
                                                Kernel::Point_3(b.x, b.y, b.z), Kernel::Point_3(c.x, c.y, c.z));
  return s == CGAL::POSITIVE ? 1 : s == CGAL::NEGATIVE ? -1 : 0;
}

constexpr std::array<double, 10> kBinEdges{-1.0, -0.5, 0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0};

bool finite(const Point3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

std::array<Point3, 8> hex_points(const HexMesh& mesh, HexId h) {
  std::array<Point3, 8> p;
  const auto hv = mesh.hex(h);
  for (int i = 0; i < 8; ++i) p[i] = mesh.point(VertexId(hv[i]));
  return p;
}

namespace {

// Lane l of a batch from the hex's corner points.
template <std::size_t N>
void load_lane(const std::array<Point3, 8>& p, std::size_t l, detail::HexBatch<N>& batch) {
  for (int c = 0; c < 8; ++c) {
    batch.x[c][l] = p[c].x;
    batch.y[c][l] = p[c].y;
    batch.z[c][l] = p[c].z;
  }
}

// Lane l's geometry: the exact predicate decides the signs the filter left open, and the scaled
// Jacobian takes the exact sign of each corner.
template <std::size_t N>
HexGeometry finish_lane(const std::array<Point3, 8>& p, std::size_t l, const detail::HexBatchMeasures<N>& m) {
  HexGeometry g;
  double scaled = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const auto& n = cell::kCornerNeighbours[c];
    g.corner_jacobian[c] = m.corner_jacobian[c][l];
    const double sign = m.filtered_sign[c][l];
    g.corner_sign[c] = sign != detail::kUndecidedSign ? static_cast<int>(sign) : exact_sign(p[c], p[n[0]], p[n[1]], p[n[2]]);
    // The normalised determinant has the sign of the plain one in exact arithmetic; take the
    // exact sign so that rounding cannot turn an inverted corner into a positive value.
    scaled = std::min(scaled, g.corner_sign[c] * m.unit_magnitude[c][l]);
  }
  // Centre: the three principal axes.
  g.scaled_jacobian = std::min(scaled, m.centre[l]);
  return g;
}

}  // namespace

HexGeometry hex_geometry(const std::array<Point3, 8>& p) {
  detail::HexBatch<2> batch;
  for (std::size_t l = 0; l < 2; ++l) load_lane(p, l, batch);
  detail::HexBatchMeasures<2> m;
  detail::measure_hex_batch(batch, m);
  return finish_lane(p, 0, m);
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
// numbers whatever the thread count. Inside a block, the measured hexes go through the
// floating-point measures detail::kHexLanes at a time (hex_measures.h), in hex order.
std::vector<Partial> measure_blocks(const HexMesh& mesh, const std::vector<std::uint8_t>& skip_hex) {
  constexpr std::size_t kBlock = 4096;
  static_assert(kBlock % detail::kHexLanes == 0);
  const std::size_t blocks = (mesh.hex_count() + kBlock - 1) / kBlock;
  std::vector<Partial> partial(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    const std::size_t end = std::min(mesh.hex_count(), (b + 1) * kBlock);
    std::array<std::uint32_t, detail::kHexLanes> hexes{};
    std::array<std::array<Point3, 8>, detail::kHexLanes> points{};
    detail::HexBatch<detail::kHexLanes> batch;
    detail::HexBatchMeasures<detail::kHexLanes> m;
    std::size_t lanes = 0;
    auto flush = [&] {
      // Unused lanes repeat the last hex: computed, never read.
      for (std::size_t l = lanes; l < detail::kHexLanes; ++l) load_lane(points[lanes - 1], l, batch);
      detail::measure_hex_batch(batch, m);
      for (std::size_t l = 0; l < lanes; ++l) partial[b].add(hexes[l], finish_lane(points[l], l, m));
      lanes = 0;
    };
    for (std::size_t h = b * kBlock; h < end; ++h) {
      if (skip_hex[h]) continue;
      hexes[lanes] = static_cast<std::uint32_t>(h);
      points[lanes] = hex_points(mesh, HexId(static_cast<std::uint32_t>(h)));
      load_lane(points[lanes], lanes, batch);
      if (++lanes == detail::kHexLanes) flush();
    }
    if (lanes > 0) flush();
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
