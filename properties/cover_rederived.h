// The main sheets re-derived from the documented rule (docs/definitions.md, "Main sheets") by
// code of its own: plain walks over the relation list, not a call into the cover search. A
// fault in the walk order or a tie-break passes every property that only checks the chosen set
// is a cover and irredundant, but changes which cover is chosen, and fails this one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reference/sheets/sheet_decomposition.h"

namespace hexproof::properties {

// The distinct candidate covers in order of first discovery (start sheet 0, 1, ...; for each,
// the depth-first walk then the breadth-first one), each after redundancy removal, increasing.
// Sheets or chords alike (instantiated for both).
template <class Ids>
std::vector<std::vector<typename Ids::ClassId>> rederived_candidate_covers(const ClassDecomposition<Ids>& d);

// The main set, the candidate count and the ranked top candidates equal the re-derived ones
// (candidates ranked by the matrix's score, then fewer sheets, then smaller id list).
template <class Ids>
std::string main_sheets_rederived(const ClassDecomposition<Ids>& d);

}  // namespace hexproof::properties
