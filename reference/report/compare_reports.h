// Comparing two structure reports (docs/report.schema.json) up to renumbering: singular curves
// are matched by their edges (vertex pairs), components by their hex sets, sheets by their
// component sets, and matrix entries through the sheet matching. Another implementation only
// needs to write the subset described in docs/validating-your-implementation.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexproof {

struct ReportComparison {
  std::vector<std::string> differences;  // readable, most important first
  std::size_t compared = 0;              // number of items compared
  bool agree() const { return differences.empty(); }
};

// `tolerance` is relative, for real numbers (complexity, matrix entries, quality).
ReportComparison compare_reports(const nlohmann::json& reference, const nlohmann::json& other, double tolerance = 1e-9);

}  // namespace hexproof
