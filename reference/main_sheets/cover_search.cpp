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

class Coverage {
 public:
  Coverage(const CoverSearchInput& in, const std::vector<std::uint8_t>& coverable, std::size_t coverable_count)
      : in_(in), bits_((in.cell_count + 63) / 64, 0), coverable_(coverable), remaining_(coverable_count) {}
  void add(u32 c) {
    for (u32 cell : (*in_.class_cells)[c]) {
      std::uint64_t& w = bits_[cell / 64];
      const std::uint64_t bit = std::uint64_t{1} << (cell % 64);
      if (!(w & bit)) {
        w |= bit;
        remaining_ -= coverable_[cell];
      }
    }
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
  const std::vector<std::uint8_t>& coverable_;
  std::size_t remaining_;
};

class Search {
 public:
  explicit Search(const CoverSearchInput& in) : in_(in) {
    coverable_.assign(in.cell_count, 0);
    for (u32 c : in.class_cells->items) coverable_[c] = 1;
    coverable_count_ = static_cast<std::size_t>(std::count(coverable_.begin(), coverable_.end(), 1));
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
      const std::vector<u32>& next = best_neighbours(stack.back(), /*all_ties=*/false);
      if (next.empty()) {
        stack.pop_back();
        continue;
      }
      const u32 n = next[0];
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
      // take() does not touch the scratch list best_neighbours returns.
      for (u32 n : best_neighbours(cur, /*all_ties=*/true)) {
        take(n);
        queue.push_back(n);
        if (cov_->complete()) break;
      }
    }
    return finish();
  }

 private:
  void begin(u32 start) {
    taken_.assign(in_.class_cells->size(), 0);
    restart_cursor_ = 0;
    set_.clear();
    cov_.emplace(in_, coverable_, coverable_count_);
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
  // Untaken neighbours of `cur` with the least overlap, more cells first, then lower id; only
  // the first unless `all_ties`.
  // The list lives in a scratch vector reused from call to call.
  const std::vector<u32>& best_neighbours(u32 cur, bool all_ties) {
    const ClassRelations& rel = *in_.relations;
    const auto nb = rel.neighbours[cur];
    const auto idx = rel.neighbour_relation[cur];
    u32 best_overlap = 0xFFFFFFFFu;
    for (std::size_t k = 0; k < nb.size(); ++k) {
      if (!taken_[nb[k]]) best_overlap = std::min(best_overlap, rel.list[idx[k]].shared_cells);
    }
    std::vector<u32>& out = neighbours_scratch_;
    out.clear();
    auto size = [&](u32 c) { return (*in_.class_cells)[c].size(); };
    for (std::size_t k = 0; k < nb.size(); ++k) {
      if (taken_[nb[k]] || rel.list[idx[k]].shared_cells != best_overlap) continue;
      // Only the first: the largest, the lowest id among equals (rows are in id order).
      if (!all_ties && !out.empty()) {
        if (size(nb[k]) > size(out[0])) out[0] = nb[k];
        continue;
      }
      out.push_back(nb[k]);
    }
    if (all_ties) std::stable_sort(out.begin(), out.end(), [&](u32 a, u32 b) { return size(a) > size(b); });
    return out;
  }
  std::vector<u32> finish() {
    std::vector<u32> s = set_;
    std::sort(s.begin(), s.end());
    return s;
  }

  const CoverSearchInput& in_;
  std::vector<std::uint8_t> coverable_;
  std::size_t coverable_count_ = 0;
  std::vector<std::uint8_t> taken_;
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
  for (u32 c : set) {
    if (!removed[c]) out.push_back(c);
    removed[c] = 0;
    for (u32 cell : (*in.class_cells)[c]) count[cell] = 0;
  }
  std::sort(out.begin(), out.end());
  return out;
}

// One worker's state: a search and the redundancy counters, reused from start to start.
struct CoverWorker {
  explicit CoverWorker(const CoverSearchInput& in) : search(in), scratch(in) {}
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
  tbb::enumerable_thread_specific<std::optional<CoverWorker>> workers;
  tbb::parallel_for(tbb::blocked_range<u32>(0, n), [&](const tbb::blocked_range<u32>& range) {
    std::optional<CoverWorker>& w = workers.local();
    if (!w) w.emplace(in);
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
