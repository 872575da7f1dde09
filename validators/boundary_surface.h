// The boundary faces (faces used by one hex) and, for each edge of them, the boundary faces it
// bounds, gathered from the boundary faces' own four edges instead of from every edge's fan: the
// boundary checks then cost in proportion to the boundary, and the gathering runs in parallel.
// The same sets as reading each edge's fan (a boundary face is one of its only hex's two faces at
// each of its edges, so it sits beside that hex's slot in the edge's fan).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/topology/topology.h"

namespace hexproof::validators {

class BoundarySurface {
 public:
  explicit BoundarySurface(const Topology& topo);

  // Boundary face ids in increasing order; the "index" of a boundary face is its place here.
  std::span<const std::uint32_t> faces() const { return faces_; }
  // The edges with at least one boundary face, as runs in increasing edge order; the run's
  // distinct boundary faces as indices into faces(), increasing.
  std::size_t run_count() const { return run_start_.size() - 1; }
  EdgeId run_edge(std::size_t r) const { return EdgeId(static_cast<std::uint32_t>(pairs_[run_start_[r]] >> 32)); }
  std::size_t run_size(std::size_t r) const { return run_start_[r + 1] - run_start_[r]; }
  std::uint32_t run_face(std::size_t r, std::size_t k) const {
    return static_cast<std::uint32_t>(pairs_[run_start_[r] + k]);
  }

 private:
  std::vector<std::uint32_t> faces_;
  std::vector<std::uint64_t> pairs_;  // edge << 32 | face index, sorted, without repeats
  std::vector<std::size_t> run_start_;
};

// Sorts `v` in parallel (TBB) and drops repeats: the result depends only on the values.
void sort_unique(std::vector<std::uint64_t>& v);

}  // namespace hexproof::validators
