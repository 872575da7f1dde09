#include "validators/boundary_surface.h"

#include <algorithm>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace hexproof::validators {
namespace {

using u32 = std::uint32_t;
using u64 = std::uint64_t;

// The boundary face ids in increasing order: counted per fixed block of faces, in parallel, then
// each block fills its own place.
std::vector<u32> boundary_face_ids(const Topology& topo) {
  constexpr std::size_t kBlock = std::size_t{1} << 15;
  const std::size_t nf = topo.face_count(), blocks = (nf + kBlock - 1) / kBlock;
  std::vector<std::size_t> start(blocks + 1, 0);
  auto each_in_block = [&](std::size_t b, auto f) {
    for (std::size_t i = b * kBlock; i < std::min(nf, (b + 1) * kBlock); ++i) {
      if (topo.face_on_boundary(FaceId(static_cast<u32>(i)))) f(static_cast<u32>(i));
    }
  };
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) { each_in_block(b, [&](u32) { ++start[b + 1]; }); });
  for (std::size_t b = 0; b < blocks; ++b) start[b + 1] += start[b];
  std::vector<u32> out(start[blocks]);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::size_t at = start[b];
    each_in_block(b, [&](u32 f) { out[at++] = f; });
  });
  return out;
}

}  // namespace

void sort_unique(std::vector<u64>& v) {
  tbb::parallel_sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

BoundarySurface::BoundarySurface(const Topology& topo) : faces_(boundary_face_ids(topo)) {
  pairs_.resize(4 * faces_.size());
  tbb::parallel_for(std::size_t{0}, faces_.size(), [&](std::size_t i) {
    const auto edges = topo.face_edges(FaceId(faces_[i]));
    for (int k = 0; k < 4; ++k) pairs_[4 * i + k] = u64{edges[k].value} << 32 | i;
  });
  sort_unique(pairs_);  // a face listing one edge twice (repeated vertices) counts once
  run_start_.push_back(0);
  for (std::size_t i = 1; i <= pairs_.size(); ++i) {
    if (i == pairs_.size() || pairs_[i] >> 32 != pairs_[i - 1] >> 32) run_start_.push_back(i);
  }
}

}  // namespace hexproof::validators
