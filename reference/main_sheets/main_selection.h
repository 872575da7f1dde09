// Ranking candidate covers and choosing the main set ([Xu18] §4.3 step (c)): the
// candidate with the highest ||M - diag(M)||_F per class wins; ties go to fewer classes, then to
// the lexicographically smaller id list. Shared by main sheets and main chords.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/main_sheets/cover_search.h"
#include "reference/matrix/complexity_matrix.h"

namespace hexproof {

struct RankedCandidate {
  std::vector<std::uint32_t> members;
  double score = 0;
};

struct MainSelection {
  std::vector<std::uint32_t> main;  // increasing ids
  SubsetMetrics main_metrics;       // the matrix restricted to the main set
  SubsetMetrics all_metrics;        // the matrix of every class
  double effectiveness = 0;         // ||M_main||_F / ||M_all||_F
  std::size_t candidate_count = 0;
  std::vector<RankedCandidate> top;  // best candidates first (at most 5)
};

// `include_all_set` adds the set of every class as a candidate (the released code does).
MainSelection select_main(const ComplexityMatrix& matrix, const CoverSearchInput& search, bool include_all_set);

}  // namespace hexproof
