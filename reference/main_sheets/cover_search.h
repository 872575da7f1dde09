// Greedy cover with backtracking ([Xu18] §4.3, steps (a) and (b)): the one routine
// behind main sheets (classes = base-complex sheets, cells = components) and main chords
// (classes = chords of a dual surface, cells = its 2D components).
//
// From every class, a depth-first and a breadth-first walk over the relation graph add classes
// until every coverable cell is covered. The next class is a neighbour of the current one, not
// yet taken, with the fewest cells shared with it; ties go to the class with more cells, then
// to the lower id (no randomness). A depth-first walk with no untaken neighbour backtracks to
// the previous class; when nothing is left to backtrack to (a disconnected graph), the lowest
// id class covering an uncovered cell restarts it. Then redundant classes are removed and
// duplicate sets dropped.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/common/csr.h"
#include "reference/relations/class_relations.h"

namespace hexproof {

// Which removable class goes first when removing redundancy (a class is removable when every
// one of its cells is covered by another class still in the set).
enum class RedundancyOrder {
  kSmallestFirst,  // the paper: keeps large classes, so few classes and little overlap
  kLargestFirst    // the released code (descending size)
};

// The search's arguments; it reads them during the call and keeps nothing. Classes are the
// ClassIds of `Ids` (SheetIds, ChordIds); class_cells holds raw cell ids.
template <class Ids>
struct CoverSearchInput {
  const detail::Csr<std::uint32_t>& class_cells;  // per class, increasing cell ids
  std::size_t cell_count = 0;
  const ClassRelations<Ids>& relations;  // neighbours and shared-cell counts
  RedundancyOrder redundancy = RedundancyOrder::kSmallestFirst;
};

// Distinct candidate sets (each increasing), in order of first discovery (start class, then
// DFS before BFS).
template <class Ids>
std::vector<std::vector<typename Ids::ClassId>> candidate_covers(const CoverSearchInput<Ids>& input);

// Removes redundant classes from `set` (taken as a set: order and repeats do not matter) in the
// input's order (among classes of equal size, higher ids first); the result is increasing.
// Every class of `set` must be below the input's class count (unchecked).
// Exposed for tests and for the property catalogue.
template <class Ids>
std::vector<typename Ids::ClassId> remove_redundant(std::vector<typename Ids::ClassId> set,
                                                    const CoverSearchInput<Ids>& input);

extern template std::vector<std::vector<SheetId>> candidate_covers(const CoverSearchInput<SheetIds>&);
extern template std::vector<std::vector<ChordId>> candidate_covers(const CoverSearchInput<ChordIds>&);
extern template std::vector<SheetId> remove_redundant(std::vector<SheetId>, const CoverSearchInput<SheetIds>&);
extern template std::vector<ChordId> remove_redundant(std::vector<ChordId>, const CoverSearchInput<ChordIds>&);

}  // namespace hexproof
