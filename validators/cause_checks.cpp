#include "validators/cause_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "validators/coincident_points.h"
#include "validators/parallel_flags.h"

namespace hexproof::validators {
namespace {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 point(const HexMesh& m, std::uint32_t v) { return {m.coords[3 * v], m.coords[3 * v + 1], m.coords[3 * v + 2]}; }

// Squared distance from p to triangle abc (closest point by Voronoi regions).
double distance2_to_triangle(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto at = [&](double u, double v) {  // a + u ab + v ac
    const V3 q = {a[0] + u * ab[0] + v * ac[0], a[1] + u * ab[1] + v * ac[1], a[2] + u * ab[2] + v * ac[2]};
    const V3 d = sub(p, q);
    return dot(d, d);
  };
  if (d1 <= 0 && d2 <= 0) return at(0, 0);
  const V3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return at(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);
  const V3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return at(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double denom = 1 / (va + vb + vc);
  return at(vb * denom, vc * denom);
}

std::vector<std::uint8_t> used_vertices(const HexMesh& m) {
  std::vector<std::uint8_t> used(m.vertex_count(), 0);
  for (std::uint32_t v : m.hex_vertices) used[v] = 1;
  return used;
}

}  // namespace

double Box3::diagonal() const {
  const V3 d = sub(hi, lo);
  return std::sqrt(dot(d, d));
}

Box3 bounding_box(const std::vector<double>& coords) {
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = coords.empty() ? 0 : coords[k];
    b.hi[k] = b.lo[k];
  }
  for (std::size_t i = 0; i + 2 < coords.size(); i += 3) {
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], coords[i + k]);
      b.hi[k] = std::max(b.hi[k], coords[i + k]);
    }
  }
  return b;
}

void add_cause_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report) {
  CheckResult same = CheckResult::make(
      "coincident_vertices", "vertex",
      "A vertex used by a hex lies exactly at the point of another vertex id of the mesh (a likely cause of "
      "inverted or flat hexes).",
      Severity::kWarning);
  CheckResult hexes =
      CheckResult::make("hex_at_coincident_vertices", "hex",
                        "A hex has a corner at a point that another vertex id also has.", Severity::kWarning);
  // A vertex is used exactly when some hex lists it, i.e. its hex list is not empty.
  const std::vector<std::uint8_t> used = parallel_flags<NoScratch>(mesh.vertex_count(), [&](std::size_t v, NoScratch&) {
    return std::uint8_t{!topo.vertex_hexes(VertexId(static_cast<std::uint32_t>(v))).empty()};
  });
  const std::vector<std::uint8_t> coincident = validators::coincident_point_flags(mesh.coords, used);
  for (std::uint32_t v = 0; v < coincident.size(); ++v)
    if (coincident[v]) same.add(v);
  const std::vector<std::uint8_t> at = parallel_flags<NoScratch>(mesh.hex_count(), [&](std::size_t h, NoScratch&) {
    const auto vs = mesh.hex(HexId(static_cast<std::uint32_t>(h)));
    return std::uint8_t{std::any_of(vs.begin(), vs.end(), [&](std::uint32_t v) { return coincident[v] != 0; })};
  });
  for (std::size_t h = 0; h < at.size(); ++h) {
    if (at[h]) hexes.add(h);
  }
  report.checks.push_back(std::move(same));
  report.checks.push_back(std::move(hexes));
}

CheckResult far_outside_check(const HexMesh& output, const Box3& box) {
  CheckResult c = CheckResult::make("vertex_far_outside_input", "vertex",
                                    "A vertex lies farther than one bounding-box diagonal outside the input's box.",
                                    Severity::kWarning);
  const double d = box.diagonal();
  const std::vector<std::uint8_t> used = used_vertices(output);
  for (std::uint32_t v = 0; v < output.vertex_count(); ++v) {
    if (!used[v]) continue;
    const V3 p = point(output, v);
    bool far = false;
    for (int k = 0; k < 3; ++k) far |= !(p[k] >= box.lo[k] - d && p[k] <= box.hi[k] + d);  // NaN too
    if (far) c.add(v);
  }
  return c;
}

CheckResult moved_boundary_check(const HexMesh& output, const Topology& otopo, const HexMesh& input,
                                 const Topology& itopo) {
  CheckResult c =
      CheckResult::make("boundary_vertex_off_input_boundary", "vertex",
                        "A boundary vertex of the output is not on the input's boundary surface.", Severity::kWarning);
  std::vector<std::array<V3, 3>> triangles;
  for (FaceId f : itopo.faces()) {
    if (!itopo.face_on_boundary(f)) continue;
    const auto q = itopo.face_vertices(f);
    const V3 a = point(input, q[0].value), b = point(input, q[1].value), cc = point(input, q[2].value),
             d = point(input, q[3].value);
    triangles.push_back({a, b, cc});
    triangles.push_back({a, cc, d});
  }
  const double tol = 1e-6 * bounding_box(input.coords).diagonal();
  std::vector<std::uint8_t> on_boundary(output.vertex_count(), 0);
  for (FaceId f : otopo.faces())
    if (otopo.face_on_boundary(f))
      for (VertexId v : otopo.face_vertices(f)) on_boundary[v.value] = 1;
  for (std::uint32_t v = 0; v < output.vertex_count(); ++v) {
    if (!on_boundary[v]) continue;
    const V3 p = point(output, v);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : triangles) best = std::min(best, distance2_to_triangle(p, t[0], t[1], t[2]));
    if (!(best <= tol * tol)) c.add(v);
  }
  return c;
}

}  // namespace hexproof::validators
