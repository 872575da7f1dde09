// Which vertices share their exact point with another vertex: the search behind the
// `coincident_vertices` cause check.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace hexproof::validators {

// One flag per vertex of `coords` (3 per vertex): 1 when the vertex is a candidate (`candidate[v]`
// != 0) and another candidate has exactly its point (== on each coordinate, so -0.0 and 0.0
// agree). The coordinates must be finite (the readers guarantee it). The candidates are bucketed
// by a hash of their point (a counting sort) and each bucket is compared alone, in parallel:
// linear time on any mesh, and a bucket that many points hash into is sorted, not compared
// pairwise. The flags do not depend on the thread count.
std::vector<std::uint8_t> coincident_point_flags(std::span<const double> coords,
                                                 std::span<const std::uint8_t> candidate);

}  // namespace hexproof::validators
