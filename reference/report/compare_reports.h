// Comparing two structure reports (docs/report.schema.json) up to renumbering: singular curves
// are matched by their edges (vertex pairs), components by their hex sets, sheets by their
// component sets, and matrix entries through the sheet matching. Another implementation only
// needs to write the subset described in docs/validating-your-implementation.md: a key of the
// reference that the other report lacks is not compared (and listed in `not_compared`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexproof {

// Keys are dotted paths of the reference report ("singularities.curve_count") or the names of
// the matched lists ("singularities.curves", "base_complex.component_list", "sheets.list",
// "sheets.list.i2", "sheets.list.i3", "relations.list"). A key also selects every key below
// it: "complexity" selects complexity.all, complexity.main and complexity.effectiveness.
struct CompareOptions {
  double tolerance = 1e-9;          // relative, for real numbers (complexity, matrix entries, quality)
  std::vector<std::string> keys;    // when not empty: compare these only, each required in the other
  std::vector<std::string> ignore;  // never compare these
};

struct ReportDifference {
  std::string key;
  std::string text;                        // readable, without the key
  std::optional<double> reference, other;  // for numbers
  std::string line() const { return key + ": " + text; }
};

struct ReportComparison {
  std::vector<ReportDifference> items;    // most important first
  std::vector<std::string> differences;   // items[i].line()
  std::vector<std::string> not_compared;  // reference keys the other report lacks
  std::size_t compared = 0;               // number of items compared
  bool agree() const { return differences.empty(); }
};

// True when `key` is `selector` or lies below it.
bool key_selected(const std::string& key, const std::string& selector);

// Compares `other` with `reference` (a report hexproof wrote) key by key, then the matched
// lists. A key `other` lacks is listed in `not_compared` (or is a difference when
// `options.keys` asks for it), a scalar of another type is a difference. Throws InputError when
// a list entry of either report does not follow docs/report.schema.json (a relation without
// "m", an edge that is not a vertex pair, an id that is not an integer).
ReportComparison compare_reports(const nlohmann::json& reference, const nlohmann::json& other,
                                 const CompareOptions& options);
// The same with default options and the given tolerance.
ReportComparison compare_reports(const nlohmann::json& reference, const nlohmann::json& other, double tolerance = 1e-9);

}  // namespace hexproof
