#include "validators/validation_report.h"

namespace hexproof::validators {

bool ValidationReport::valid() const {
  for (const CheckResult& c : checks) {
    if (c.failed()) return false;
  }
  return true;
}

const CheckResult* ValidationReport::find(const std::string& name) const {
  for (const CheckResult& c : checks) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kInfo:
      return "info";
  }
  return "error";
}

nlohmann::json to_json(const ValidationReport& r) {
  nlohmann::json j;
  j["mesh"] = {{"vertices", r.vertices},
               {"hexes", r.hexes},
               {"faces", r.faces},
               {"edges", r.edges},
               {"boundary_faces", r.boundary_faces}};
  j["valid"] = r.valid();
  j["euler"] = {{"volume", r.euler_volume}, {"boundary_components", r.euler_boundary}};
  nlohmann::json checks = nlohmann::json::array();
  for (const CheckResult& c : r.checks) {
    checks.push_back({{"name", c.name},
                      {"description", c.description},
                      {"severity", severity_name(c.severity)},
                      {"element", c.element},
                      {"count", c.count},
                      {"examples", c.examples},
                      {"passed", !c.failed()}});
  }
  j["checks"] = checks;
  // Derived lists for scripts that only want names.
  nlohmann::json failed = nlohmann::json::array(), warnings = nlohmann::json::array();
  for (const CheckResult& c : r.checks) {
    if (c.failed()) failed.push_back(c.name);
    if (c.severity != Severity::kError && c.count > 0) warnings.push_back(c.name);
  }
  j["failed_checks"] = failed;
  j["warning_checks"] = warnings;
  const QualityStats& q = r.quality;
  j["quality"] = {{"computed", q.computed},
                  {"measured_hexes", q.measured_hexes},
                  {"min_scaled_jacobian", q.min_scaled_jacobian},
                  {"mean_scaled_jacobian", q.mean_scaled_jacobian},
                  {"max_scaled_jacobian", q.max_scaled_jacobian},
                  {"inverted", q.inverted},
                  {"degenerate", q.degenerate},
                  {"min_corner_jacobian", q.min_corner_jacobian},
                  {"untangling_objective", q.untangling_objective},
                  {"histogram", {{"edges", q.histogram_edges}, {"counts", q.histogram}}}};
  return j;
}

}  // namespace hexproof::validators
