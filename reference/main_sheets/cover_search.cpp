#include "reference/main_sheets/cover_search.h"

#include <algorithm>
#include <deque>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace hexproof {
namespace {

using u32 = std::uint32_t;

// Every cell a class lists is coverable, so a walk is complete once it has covered as many
// distinct cells as all classes together list.
class Coverage {
 public:
  Coverage(const CoverSearchInput& in, std::size_t coverable_count)
      : in_(in), bits_((in.cell_count + 63) / 64, 0), remaining_(coverable_count) {}
  void add(u32 c) {
    // Branch-free, with the count in a register: this loop is the walks' inner loop.
    std::size_t fresh = 0;
    std::uint64_t* bits = bits_.data();
    for (u32 cell : (*in_.class_cells)[c]) {
      const std::uint64_t w = bits[cell / 64];
      const std::uint64_t bit = std::uint64_t{1} << (cell % 64);
      fresh += (w & bit) == 0;
      bits[cell / 64] = w | bit;
    }
    remaining_ -= fresh;
  }
  bool covers_new(u32 c) const {
    for (u32 cell : (*in_.class_cells)[c]) {
      if (!(bits_[cell / 64] & (std::uint64_t{1} << (cell % 64)))) return true;
    }
    return false;
  }
  bool complete() const { return remaining_ == 0; }

 private:
  const CoverSearchInput& in_;
  std::vector<std::uint64_t> bits_;
  std::size_t remaining_;
};

// Per class, its neighbours in the order the walks prefer them: least overlap first, then more
// cells, then lower id. Built once per search input and shared by every start, so a walk finds
// its next class by skipping taken entries instead of rescanning and re-sorting the row.
struct RankedNeighbours {
  explicit RankedNeighbours(const CoverSearchInput& in) {
    const ClassRelations& rel = *in.relations;
    const u32 n = static_cast<u32>(in.class_cells->size());
    offsets.assign(rel.neighbours.offsets.begin(), rel.neighbours.offsets.end());
    ids.resize(rel.neighbours.items.size());
    overlap.resize(ids.size());
    std::vector<u32> order;
    for (u32 c = 0; c < n; ++c) {
      const auto nb = rel.neighbours[c];
      const auto idx = rel.neighbour_relation[c];
      order.resize(nb.size());
      for (u32 k = 0; k < nb.size(); ++k) order[k] = k;
      auto size = [&](u32 k) { return (*in.class_cells)[nb[k]].size(); };
      auto shared = [&](u32 k) { return rel.list[idx[k]].shared_cells; };
      std::sort(order.begin(), order.end(), [&](u32 x, u32 y) {
        if (shared(x) != shared(y)) return shared(x) < shared(y);
        if (size(x) != size(y)) return size(x) > size(y);
        return nb[x] < nb[y];
      });
      for (u32 k = 0; k < nb.size(); ++k) {
        ids[offsets[c] + k] = nb[order[k]];
        overlap[offsets[c] + k] = shared(order[k]);
      }
    }
  }
  std::vector<u32> offsets, ids, overlap;
};

class Search {
 public:
  Search(const CoverSearchInput& in, const RankedNeighbours& ranked) : in_(in), ranked_(ranked) {
    std::vector<std::uint8_t> coverable(in.cell_count, 0);
    for (u32 c : in.class_cells->items) coverable[c] = 1;
    coverable_count_ = static_cast<std::size_t>(std::count(coverable.begin(), coverable.end(), 1));
  }

  std::vector<u32> dfs(u32 start) {
    begin(start);
    std::vector<u32> stack = {start};
    while (!cov_->complete()) {
      if (stack.empty()) {
        const u32 r = restart();
        take(r);
        stack.push_back(r);
        continue;
      }
      const u32 n = first_untaken(stack.back());
      if (n == kNoClass) {
        stack.pop_back();
        continue;
      }
      take(n);
      stack.push_back(n);
    }
    return finish();
  }

  std::vector<u32> bfs(u32 start) {
    begin(start);
    std::deque<u32> queue = {start};
    while (!cov_->complete()) {
      if (queue.empty()) {
        const u32 r = restart();
        take(r);
        queue.push_back(r);
        continue;
      }
      const u32 cur = queue.front();
      queue.pop_front();
      // take() does not touch the scratch list best_ties returns.
      for (u32 n : best_ties(cur)) {
        take(n);
        queue.push_back(n);
        if (cov_->complete()) break;
      }
    }
    return finish();
  }

 private:
  static constexpr u32 kNoClass = 0xFFFFFFFFu;
  void begin(u32 start) {
    taken_.assign(in_.class_cells->size(), 0);
    cursor_.assign(ranked_.offsets.begin(), ranked_.offsets.end() - 1);
    restart_cursor_ = 0;
    set_.clear();
    cov_.emplace(in_, coverable_count_);
    take(start);
  }
  void take(u32 c) {
    taken_[c] = 1;
    set_.push_back(c);
    cov_->add(c);
  }
  // Coverage only grows, so a class that is taken or covers nothing new stays so: the scan
  // resumes where it stopped instead of from 0.
  u32 restart() {
    for (; restart_cursor_ < in_.class_cells->size(); ++restart_cursor_) {
      const u32 c = restart_cursor_;
      if (!taken_[c] && cov_->covers_new(c)) return c;
    }
    return 0;  // unreachable while some coverable cell is uncovered
  }
  // The preferred untaken neighbour of `cur` (least overlap, more cells, lower id), or
  // kNoClass. Classes are only ever taken during a walk, so the row's cursor only moves on.
  u32 first_untaken(u32 cur) {
    u32& k = cursor_[cur];
    const u32 end = ranked_.offsets[cur + 1];
    while (k < end && taken_[ranked_.ids[k]]) ++k;
    return k < end ? ranked_.ids[k] : kNoClass;
  }
  // All untaken neighbours of `cur` with the least overlap, more cells first, then lower id.
  // The list lives in a scratch vector reused from call to call.
  const std::vector<u32>& best_ties(u32 cur) {
    std::vector<u32>& out = neighbours_scratch_;
    out.clear();
    const u32 first = first_untaken(cur);
    if (first == kNoClass) return out;
    const u32 end = ranked_.offsets[cur + 1];
    const u32 overlap = ranked_.overlap[cursor_[cur]];
    for (u32 k = cursor_[cur]; k < end && ranked_.overlap[k] == overlap; ++k) {
      if (!taken_[ranked_.ids[k]]) out.push_back(ranked_.ids[k]);
    }
    return out;
  }
  std::vector<u32> finish() {
    std::vector<u32> s = set_;
    std::sort(s.begin(), s.end());
    return s;
  }

  const CoverSearchInput& in_;
  const RankedNeighbours& ranked_;
  std::size_t coverable_count_ = 0;
  std::vector<std::uint8_t> taken_;
  std::vector<u32> cursor_;
  std::vector<u32> set_, neighbours_scratch_;
  std::optional<Coverage> cov_;
  u32 restart_cursor_ = 0;
};


// Scratch counters of remove_redundant, all zero between calls (only touched entries are
// reset, so a call costs the size of the set, not of the mesh).
struct RedundancyScratch {
  explicit RedundancyScratch(const CoverSearchInput& in) : count(in.cell_count, 0), removed(in.class_cells->size(), 0) {}
  std::vector<u32> count;
  std::vector<std::uint8_t> removed;
};

std::vector<u32> remove_redundant(std::vector<u32> set, const CoverSearchInput& in, RedundancyScratch& scratch) {
  std::vector<u32>& count = scratch.count;
  for (u32 c : set) {
    for (u32 cell : (*in.class_cells)[c]) ++count[cell];
  }
  const bool largest_first = in.redundancy == RedundancyOrder::kLargestFirst;
  std::vector<u32> order = set;
  std::sort(order.begin(), order.end(), [&](u32 a, u32 b) {
    const auto sa = (*in.class_cells)[a].size(), sb = (*in.class_cells)[b].size();
    if (sa != sb) return largest_first ? sa > sb : sa < sb;
    return a > b;
  });
  // One pass suffices: removing a class only lowers counts, so a class kept at its turn can
  // never become removable later (the released code's repeat-until-stable loop adds nothing).
  std::vector<std::uint8_t>& removed = scratch.removed;
  for (u32 c : order) {
    const auto cells = (*in.class_cells)[c];
    const bool redundant = std::all_of(cells.begin(), cells.end(), [&](u32 cell) { return count[cell] >= 2; });
    if (redundant) {
      removed[c] = 1;
      for (u32 cell : cells) --count[cell];
    }
  }
  std::vector<u32> out;
  std::size_t listed = 0;
  for (u32 c : set) {
    if (!removed[c]) out.push_back(c);
    removed[c] = 0;
    listed += (*in.class_cells)[c].size();
  }
  // Back to zero: the touched entries, or the whole array when that is fewer writes.
  if (listed >= count.size()) {
    std::fill(count.begin(), count.end(), 0u);
  } else {
    for (u32 c : set) {
      for (u32 cell : (*in.class_cells)[c]) count[cell] = 0;
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// One worker's state: a search and the redundancy counters, reused from start to start.
struct CoverWorker {
  CoverWorker(const CoverSearchInput& in, const RankedNeighbours& ranked) : search(in, ranked), scratch(in) {}
  Search search;
  RedundancyScratch scratch;
};

}  // namespace

std::vector<u32> remove_redundant(std::vector<u32> set, const CoverSearchInput& in) {
  RedundancyScratch scratch(in);
  return remove_redundant(std::move(set), in, scratch);
}

std::vector<std::vector<u32>> candidate_covers(const CoverSearchInput& in) {
  std::vector<std::vector<u32>> found;
  const u32 n = static_cast<u32>(in.class_cells->size());
  if (n == 0) return found;
  // The two walks of every start are independent: they run in parallel, each worker with its
  // own state, into slots indexed by start, and are merged in start order below, so the result
  // does not depend on the thread count or on scheduling.
  std::vector<std::vector<u32>> walks(2 * std::size_t{n});
  const RankedNeighbours ranked(in);
  tbb::enumerable_thread_specific<std::optional<CoverWorker>> workers;
  tbb::parallel_for(tbb::blocked_range<u32>(0, n), [&](const tbb::blocked_range<u32>& range) {
    std::optional<CoverWorker>& w = workers.local();
    if (!w) w.emplace(in, ranked);
    for (u32 start = range.begin(); start < range.end(); ++start) {
      walks[2 * std::size_t{start}] = remove_redundant(w->search.dfs(start), in, w->scratch);
      walks[2 * std::size_t{start} + 1] = remove_redundant(w->search.bfs(start), in, w->scratch);
    }
  });
  std::vector<std::vector<u32>> sorted_seen;
  for (std::vector<u32>& s : walks) {
    const auto it = std::lower_bound(sorted_seen.begin(), sorted_seen.end(), s);
    if (it != sorted_seen.end() && *it == s) continue;
    sorted_seen.insert(it, s);
    found.push_back(std::move(s));
  }
  return found;
}

}  // namespace hexproof
