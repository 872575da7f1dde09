#include "validators/validate.h"

#include <sstream>

#include "reference/mesh/errors.h"
#include "validators/boundary_checks.h"
#include "validators/cause_checks.h"
#include "validators/combinatorial_checks.h"
#include "validators/edge_valence_checks.h"
#include "validators/geometric_checks.h"
#include "validators/mitchell_checks.h"

namespace hexproof::validators {
namespace {

std::string plural(const std::string& element, std::uint64_t n) {
  if (n == 1) return element;
  if (element == "hex") return "hexes";
  if (element == "vertex") return "vertices";
  return element + "s";
}

void print_check(std::ostringstream& out, const CheckResult& c) {
  out << "  " << c.name << ": " << c.count << ' ' << plural(c.element, c.count) << ", first";
  for (std::uint64_t id : c.examples) out << ' ' << id;
  if (c.count > c.examples.size()) out << " ...";
  out << "\n    " << c.description << '\n';
}

// Whether some hex repeats a vertex, from the combinatorial checks already in `r`.
bool any_repeated_vertex(const ValidationReport& r) {
  for (const CheckResult& c : r.checks) {
    if (c.name == "hex_repeated_vertex") return c.count > 0;
  }
  return true;
}

}  // namespace

ValidationReport validate(const HexMesh& mesh, const Topology& topo, const ValidateOptions& options) {
  if (topo.vertex_count() != mesh.vertex_count() || topo.hex_count() != mesh.hex_count()) {
    throw UsageError("validate: the topology was built from another mesh (" + std::to_string(topo.vertex_count()) +
                     " vertices and " + std::to_string(topo.hex_count()) + " hexes, the mesh has " +
                     std::to_string(mesh.vertex_count()) + " and " + std::to_string(mesh.hex_count()) + ")");
  }
  ValidationReport r;
  r.vertices = mesh.vertex_count();
  r.hexes = mesh.hex_count();
  r.faces = topo.face_count();
  r.edges = topo.edge_count();
  r.boundary_faces = topo.boundary_face_count();
  // Fractions: the families' shares of the time on a large grid.
  add_combinatorial_checks(mesh, topo, r);
  options.progress.done(options.geometry ? 0.35 : 0.6);
  const std::vector<std::uint8_t> star_flags = boundary_star_flags(mesh, topo);  // read by both families
  add_boundary_checks(mesh, topo, star_flags, r);
  options.progress.done(options.geometry ? 0.5 : 0.8);
  add_mitchell_checks(topo, star_flags, r, any_repeated_vertex(r));
  add_edge_valence_checks(topo, r);
  options.progress.done(options.geometry ? 0.6 : 1.0);
  if (options.geometry) {
    add_geometric_checks(mesh, r);
    options.progress.done(0.85);
    add_cause_checks(mesh, topo, r);  // geometric too: coordinates
    options.progress.done(1.0);
  }
  return r;
}

std::string format_summary(const ValidationReport& r) {
  std::ostringstream out;
  out << "mesh: " << r.hexes << ' ' << plural("hex", r.hexes) << ", " << r.vertices << ' '
      << plural("vertex", r.vertices) << ", " << r.faces << ' ' << plural("face", r.faces) << ", " << r.edges << ' '
      << plural("edge", r.edges) << ", " << r.boundary_faces << " boundary " << plural("face", r.boundary_faces)
      << '\n';
  std::size_t failed = 0, warnings = 0;
  for (const CheckResult& c : r.checks) {
    if (c.failed()) ++failed;
    if (c.severity != Severity::kError && c.count > 0) ++warnings;
  }
  out << "result: " << (r.valid() ? "VALID" : "INVALID") << " (" << r.checks.size() << " checks, " << failed
      << " failed, " << warnings << (warnings == 1 ? " warning" : " warnings") << ")\n";
  if (failed > 0) {
    out << "failed:\n";
    for (const CheckResult& c : r.checks) {
      if (c.failed()) print_check(out, c);
    }
  }
  if (warnings > 0) {
    out << "warnings:\n";
    for (const CheckResult& c : r.checks) {
      if (c.severity != Severity::kError && c.count > 0) print_check(out, c);
    }
  }
  out << "euler: volume " << r.euler_volume << "; " << r.euler_boundary.size() << " boundary "
      << (r.euler_boundary.size() == 1 ? "component" : "components");
  constexpr std::size_t kShown = 10;
  for (std::size_t i = 0; i < r.euler_boundary.size() && i < kShown; ++i) {
    out << (i == 0 ? ": " : ", ") << r.euler_boundary[i];
  }
  if (r.euler_boundary.size() > kShown) out << ", ...";
  out << '\n';
  const QualityStats& q = r.quality;
  if (!q.computed) {
    out << "quality: not computed\n";
    return out.str();
  }
  out << "quality (" << q.measured_hexes << ' ' << plural("hex", q.measured_hexes) << "): scaled Jacobian min "
      << q.min_scaled_jacobian << " mean " << q.mean_scaled_jacobian << " max " << q.max_scaled_jacobian << '\n';
  out << "  inverted " << q.inverted << ", degenerate " << q.degenerate << ", min corner Jacobian "
      << q.min_corner_jacobian << ", untangling objective " << q.untangling_objective << '\n';
  out << "  scaled Jacobian histogram:\n";
  for (std::size_t i = 0; i < q.histogram.size() && i + 1 < q.histogram_edges.size(); ++i) {
    std::ostringstream bin;
    bin << '[' << q.histogram_edges[i] << ", " << q.histogram_edges[i + 1]
        << (i + 2 == q.histogram_edges.size() ? ']' : ')');
    out << "    " << bin.str();
    for (std::size_t pad = bin.str().size(); pad < 14; ++pad) out << ' ';
    out << q.histogram[i] << '\n';
  }
  return out.str();
}

}  // namespace hexproof::validators
