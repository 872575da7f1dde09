// Known differences for `hexproof crosscheck --explained FILE`: a tab-separated file with a
// header `key<TAB>rule<TAB>reason` (lines starting with '#' are comments), as
// corpus/PEER_DIFFERENCES.tsv lists known differences with the authors' code. A row explains a
// difference whose key it selects (reference/report/compare_reports.h) when its rule holds:
//   any                    every difference on the key
//   other>reference, other<reference, other>=reference, other<=reference
//                          a count or number that differs in that direction
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "reference/report/compare_reports.h"

namespace hexproof::properties {

struct ExplainedDifference {
  std::string key, rule, reason;
  bool explains(const ReportDifference& d) const;
};

// Reads the rows of a --explained file. Throws ParseError naming the file (and the line of a
// malformed header, a malformed row or an unknown rule) when it cannot be opened or read.
std::vector<ExplainedDifference> read_explained(const std::filesystem::path& path);

// The row that explains `d`, or nullptr.
const ExplainedDifference* explanation_of(const std::vector<ExplainedDifference>& rows, const ReportDifference& d);

}  // namespace hexproof::properties
