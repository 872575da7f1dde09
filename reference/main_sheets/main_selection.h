// Ranking candidate covers and choosing the main set ([Xu18] §4.3 step (c)): the
// candidate with the highest ||M - diag(M)||_F per class wins; ties go to fewer classes, then to
// the lexicographically smaller id list. Shared by main sheets and main chords.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/main_sheets/cover_search.h"
#include "reference/matrix/complexity_matrix.h"

namespace hexproof {

template <class Ids>
struct RankedCandidate {
  std::vector<typename Ids::ClassId> members;  // increasing
  double score = 0;
};

// The main set of one decomposition's classes (SheetIds: main sheets, ChordIds: main chords).
template <class Ids>
struct MainSelection {
  using ClassId = typename Ids::ClassId;
  std::vector<ClassId> main;        // increasing ids
  SubsetMetrics<Ids> main_metrics;  // the matrix restricted to the main set
  SubsetMetrics<Ids> all_metrics;   // the matrix of every class
  double effectiveness = 0;         // ||M_main||_F / ||M_all||_F
  std::size_t candidate_count = 0;
  std::vector<RankedCandidate<Ids>> top;  // best candidates first (at most 5)
};

// `include_all_set` adds the set of every class as a candidate (the released code does).
template <class Ids>
MainSelection<Ids> select_main(const ComplexityMatrix<Ids>& matrix, const CoverSearchInput<Ids>& search,
                               bool include_all_set);

extern template MainSelection<SheetIds> select_main(const ComplexityMatrix<SheetIds>&,
                                                    const CoverSearchInput<SheetIds>&, bool);
extern template MainSelection<ChordIds> select_main(const ComplexityMatrix<ChordIds>&,
                                                    const CoverSearchInput<ChordIds>&, bool);

}  // namespace hexproof
