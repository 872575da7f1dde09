// The result of `hexproof validate`: one entry per named check, plus quality statistics.
// The JSON form is documented in docs/report.schema.json; scripts rely on the keys
// mesh.vertices, mesh.hexes, valid, checks[].name/.count/.examples, quality.min_scaled_jacobian
// and quality.inverted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexproof::validators {

enum class Severity { kError, kWarning, kInfo };

struct CheckResult {
  std::string name;         // stable identifier, e.g. "face_shared_by_more_than_two_hexes"
  std::string description;  // one sentence for people
  Severity severity = Severity::kError;
  std::string element;                  // what `examples` are ids of: "hex", "face", "edge", "vertex", ...
  std::uint64_t count = 0;              // how many offending elements
  std::vector<std::uint64_t> examples;  // the first offending ids (at most kMaxExamples)

  static constexpr std::size_t kMaxExamples = 10;
  static CheckResult make(const char* name, const char* element, const char* description,
                          Severity severity = Severity::kError) {
    CheckResult c;
    c.name = name;
    c.element = element;
    c.description = description;
    c.severity = severity;
    return c;
  }
  void add(std::uint64_t id) {
    if (examples.size() < kMaxExamples) examples.push_back(id);
    ++count;
  }
  bool failed() const { return count > 0 && severity == Severity::kError; }
};

// Geometric statistics over the hexes whose corners all have finite coordinates. All zero (and
// `computed` false) when the geometric checks were not run.
struct QualityStats {
  bool computed = false;             // the geometric checks ran
  std::uint64_t measured_hexes = 0;  // hexes that entered the statistics
  double min_scaled_jacobian = 0;
  double mean_scaled_jacobian = 0;
  double max_scaled_jacobian = 0;
  std::uint64_t inverted = 0;            // hexes with a negative corner tetrahedron (exact sign)
  std::uint64_t degenerate = 0;          // hexes with a zero-volume corner tetrahedron (exact)
  double min_corner_jacobian = 0;        // smallest corner determinant (not normalised)
  double untangling_objective = 0;       // 0.5 * sum(|a| - a) over corner determinants
  std::vector<double> histogram_edges;   // bin edges of the scaled Jacobian histogram
  std::vector<std::uint64_t> histogram;  // counts, one fewer than edges
};

struct ValidationReport {
  std::uint64_t vertices = 0;
  std::uint64_t hexes = 0;
  std::uint64_t faces = 0;
  std::uint64_t edges = 0;
  std::uint64_t boundary_faces = 0;
  std::int64_t euler_volume = 0;             // V - E + F - H, V = vertices used by a hex
  std::vector<std::int64_t> euler_boundary;  // V - E + F of each boundary surface component
  std::vector<CheckResult> checks;
  QualityStats quality;

  bool valid() const;
  const CheckResult* find(const std::string& name) const;
};

nlohmann::json to_json(const ValidationReport& report);
const char* severity_name(Severity s);

}  // namespace hexproof::validators
