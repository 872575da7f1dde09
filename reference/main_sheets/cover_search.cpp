#include "reference/main_sheets/cover_search.h"

#include <algorithm>
#include <deque>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "reference/main_sheets/cell_masks.h"
#include "reference/mesh/ids.h"

namespace hexproof {
using detail::CellMasks;
using detail::SlicedCounts;

namespace {

using u32 = std::uint32_t;

// What the walks and the redundancy pass read of a CoverSearchInput, without its id types.
struct Classes {
  const detail::Csr<u32>& class_cells;
  std::size_t cell_count;
  RedundancyOrder redundancy;
};

// Covered cells as a bitset, filled a class's words at a time. A walk is complete once every
// word holds all the coverable cells it can (counted per word: no popcount needed).
class Coverage {
 public:
  explicit Coverage(const CellMasks& m) : m_(m), bits_(m.word_count, 0), remaining_(m.coverable_words) {}
  void add(u32 c) {
    const auto words = m_.words(c);
    const auto masks = m_.masks(c);
    std::size_t filled = 0;
    for (std::size_t i = 0; i < words.size(); ++i) {
      std::uint64_t& w = bits_[words[i]];
      const std::uint64_t full = m_.coverable_mask[words[i]];
      filled += (w != full) & ((w | masks[i]) == full);
      w |= masks[i];
    }
    remaining_ -= filled;
  }
  bool covers_new(u32 c) const {
    const auto words = m_.words(c);
    const auto masks = m_.masks(c);
    for (std::size_t i = 0; i < words.size(); ++i) {
      if ((masks[i] & ~bits_[words[i]]) != 0) return true;
    }
    return false;
  }
  bool complete() const { return remaining_ == 0; }

 private:
  const CellMasks& m_;
  std::vector<std::uint64_t> bits_;
  std::size_t remaining_;  // words not yet holding all their coverable cells
};

// Per class, its neighbours in the order the walks prefer them: least overlap first, then more
// cells, then lower id. Built once per search input and shared by every start, so a walk finds
// its next class by skipping taken entries instead of rescanning and re-sorting the row.
struct RankedNeighbours {
  template <class Ids>
  RankedNeighbours(const Classes& in, const ClassRelations<Ids>& rel) {
    using ClassId = typename Ids::ClassId;
    const u32 n = static_cast<u32>(in.class_cells.size());
    offsets.assign(1, 0);
    for (u32 c = 0; c < n; ++c) {
      offsets.push_back(offsets.back() + static_cast<u32>(rel.neighbours(ClassId(c)).size()));
    }
    ids.resize(offsets.back());
    overlap.resize(ids.size());
    std::vector<u32> order;
    for (u32 c = 0; c < n; ++c) {
      const auto nb = rel.neighbours(ClassId(c)).raw();
      const auto idx = rel.neighbour_relations(ClassId(c));
      order.resize(nb.size());
      for (u32 k = 0; k < nb.size(); ++k) order[k] = k;
      auto size = [&](u32 k) { return in.class_cells[nb[k]].size(); };
      auto shared = [&](u32 k) { return rel.list()[idx[k]].shared_cells; };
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
  Search(const Classes& in, const CellMasks& masks, const RankedNeighbours& ranked)
      : in_(in), masks_(masks), ranked_(ranked) {}

  // The walk's classes in the order it takes them when coverage is ignored, run until the
  // stack or queue is empty (`set()`, taken flags set). A walk with coverage takes a prefix of
  // this order: neither the DFS nor the BFS step reads coverage, only the stop test and the
  // restart do. True when the order holds every class (no restart could have been needed).
  bool order_ignoring_coverage(u32 start, bool depth_first) {
    reset();
    set_.push_back(start);
    taken_[start] = 1;
    if (depth_first) {
      stack_.assign(1, start);
      while (!stack_.empty()) {
        const u32 n = first_untaken(stack_.back());
        if (n == kNone) {
          stack_.pop_back();
          continue;
        }
        taken_[n] = 1;
        set_.push_back(n);
        stack_.push_back(n);
      }
    } else {
      // set_ doubles as the queue: the BFS dequeues classes in the order it takes them.
      for (std::size_t head = 0; head < set_.size(); ++head) {
        for (u32 n : best_ties(set_[head])) {
          taken_[n] = 1;
          set_.push_back(n);
        }
      }
    }
    return set_.size() == taken_.size();
  }
  const std::vector<u32>& set() const { return set_; }
  std::vector<u32> taken_increasing() const { return finish(); }
  // Drops the classes after the first `k` of set().
  void truncate(std::size_t k) {
    for (std::size_t i = k; i < set_.size(); ++i) taken_[set_[i]] = 0;
    set_.resize(k);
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
      if (n == kNone) {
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
  void reset() {
    taken_.assign(in_.class_cells.size(), 0);
    cursor_.assign(ranked_.offsets.begin(), ranked_.offsets.end() - 1);
    restart_cursor_ = 0;
    set_.clear();
  }
  void begin(u32 start) {
    reset();
    cov_.emplace(masks_);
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
    for (; restart_cursor_ < in_.class_cells.size(); ++restart_cursor_) {
      const u32 c = restart_cursor_;
      if (!taken_[c] && cov_->covers_new(c)) return c;
    }
    return 0;  // unreachable while some coverable cell is uncovered
  }
  // The preferred untaken neighbour of `cur` (least overlap, more cells, lower id), or
  // kNone. Classes are only ever taken during a walk, so the row's cursor only moves on.
  u32 first_untaken(u32 cur) {
    u32& k = cursor_[cur];
    const u32 end = ranked_.offsets[cur + 1];
    while (k < end && taken_[ranked_.ids[k]]) ++k;
    return k < end ? ranked_.ids[k] : kNone;
  }
  // All untaken neighbours of `cur` with the least overlap, more cells first, then lower id.
  // The list lives in a scratch vector reused from call to call.
  const std::vector<u32>& best_ties(u32 cur) {
    std::vector<u32>& out = neighbours_scratch_;
    out.clear();
    const u32 first = first_untaken(cur);
    if (first == kNone) return out;
    const u32 end = ranked_.offsets[cur + 1];
    const u32 overlap = ranked_.overlap[cursor_[cur]];
    for (u32 k = cursor_[cur]; k < end && ranked_.overlap[k] == overlap; ++k) {
      if (!taken_[ranked_.ids[k]]) out.push_back(ranked_.ids[k]);
    }
    return out;
  }
  // The set in increasing order (a walk takes most classes: a scan beats a sort).
  std::vector<u32> finish() const {
    std::vector<u32> s;
    s.reserve(set_.size());
    for (u32 c = 0; c < taken_.size(); ++c) {
      if (taken_[c]) s.push_back(c);
    }
    return s;
  }

  const Classes& in_;
  const CellMasks& masks_;
  const RankedNeighbours& ranked_;
  std::vector<std::uint8_t> taken_;
  std::vector<u32> cursor_;
  std::vector<u32> set_, neighbours_scratch_, stack_;
  std::optional<Coverage> cov_;
  u32 restart_cursor_ = 0;
};


// The redundancy pass's state, reused from call to call: the classes in removal order (by
// size as the input asks, higher ids first among equals), and the counters.
struct RedundancyScratch {
  RedundancyScratch(const Classes& in, const CellMasks& masks)
      : counts(masks.word_count, masks.max_classes), in_set(in.class_cells.size(), 0), removed(in_set.size(), 0) {
    order.resize(in_set.size());
    for (u32 c = 0; c < order.size(); ++c) order[c] = c;
    const bool largest_first = in.redundancy == RedundancyOrder::kLargestFirst;
    std::sort(order.begin(), order.end(), [&](u32 a, u32 b) {
      const auto sa = in.class_cells[a].size(), sb = in.class_cells[b].size();
      if (sa != sb) return largest_first ? sa > sb : sa < sb;
      return a > b;
    });
  }
  SlicedCounts counts;
  std::vector<u32> order;
  std::vector<std::uint8_t> in_set, removed;
};

// `set`: distinct classes, increasing, whose counts `scratch.counts` holds.
std::vector<u32> redundancy_pass(const std::vector<u32>& set, const CellMasks& masks, RedundancyScratch& scratch) {
  for (u32 c : set) scratch.in_set[c] = 1;
  // One pass suffices: removing a class only lowers counts, so a class kept at its turn can
  // never become removable later (the released code's repeat-until-stable loop adds nothing).
  for (u32 c : scratch.order) {
    if (!scratch.in_set[c] || !scratch.counts.all_at_least_two(masks, c)) continue;
    scratch.removed[c] = 1;
    scratch.counts.remove(masks, c);
  }
  std::vector<u32> out;
  for (u32 c : set) {
    if (!scratch.removed[c]) out.push_back(c);
    scratch.removed[c] = scratch.in_set[c] = 0;
  }
  return out;
}

// `set`: distinct classes, increasing.
std::vector<u32> remove_redundant(const std::vector<u32>& set, const CellMasks& masks, RedundancyScratch& scratch) {
  scratch.counts.clear();
  for (u32 c : set) scratch.counts.add(masks, c);
  return redundancy_pass(set, masks, scratch);
}

// One worker's state: a search and the redundancy counters, reused from start to start.
struct CoverWorker {
  CoverWorker(const Classes& in, const CellMasks& m, const RankedNeighbours& ranked)
      : masks(m), search(in, m, ranked), scratch(in, m) {}

  // A walk followed by the redundancy pass. When the walk's order ignoring coverage reaches
  // every class (a connected relation graph), the walk is the shortest prefix of that order
  // covering every coverable cell: starting from the counts of all classes, the order's last
  // class is dropped while each of its cells is counted at least twice (so the rest still
  // covers every cell). That costs the few dropped classes' words instead of every taken
  // class's words twice (coverage, then counts), and leaves the counts the redundancy pass
  // needs. Otherwise (a restart reads coverage) the walk runs with coverage.
  std::vector<u32> walk(u32 start, bool depth_first, const SlicedCounts& all_counts) {
    if (!search.order_ignoring_coverage(start, depth_first)) {
      return remove_redundant(depth_first ? search.dfs(start) : search.bfs(start), masks, scratch);
    }
    scratch.counts = all_counts;
    const std::vector<u32>& order = search.set();
    std::size_t k = order.size();
    while (k > 1 && scratch.counts.all_at_least_two(masks, order[k - 1])) {
      scratch.counts.remove(masks, order[k - 1]);
      --k;
    }
    search.truncate(k);
    return redundancy_pass(search.taken_increasing(), masks, scratch);
  }

  const CellMasks& masks;
  Search search;
  RedundancyScratch scratch;
};

// Candidate covers as raw class ids (see candidate_covers).
std::vector<std::vector<u32>> candidate_covers_raw(const Classes& in, const RankedNeighbours& ranked) {
  std::vector<std::vector<u32>> found;
  const u32 n = static_cast<u32>(in.class_cells.size());
  if (n == 0) return found;
  // The two walks of every start are independent: they run in parallel, each worker with its
  // own state, into slots indexed by start, and are merged in start order below, so the result
  // does not depend on the thread count or on scheduling.
  std::vector<std::vector<u32>> walks(2 * std::size_t{n});
  const CellMasks masks(in.class_cells, in.cell_count);
  SlicedCounts all_counts(masks.word_count, masks.max_classes);
  for (u32 c = 0; c < n; ++c) all_counts.add(masks, c);
  tbb::enumerable_thread_specific<std::optional<CoverWorker>> workers;
  tbb::parallel_for(tbb::blocked_range<u32>(0, n), [&](const tbb::blocked_range<u32>& range) {
    std::optional<CoverWorker>& w = workers.local();
    if (!w) w.emplace(in, masks, ranked);
    for (u32 start = range.begin(); start < range.end(); ++start) {
      walks[2 * std::size_t{start}] = w->walk(start, true, all_counts);
      walks[2 * std::size_t{start} + 1] = w->walk(start, false, all_counts);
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

template <class Ids>
Classes classes_of(const CoverSearchInput<Ids>& in) {
  return {in.class_cells, in.cell_count, in.redundancy};
}

template <class Id>
std::vector<Id> as_ids(const std::vector<u32>& raw) {
  std::vector<Id> out;
  out.reserve(raw.size());
  for (u32 c : raw) out.emplace_back(c);
  return out;
}

}  // namespace

template <class Ids>
std::vector<typename Ids::ClassId> remove_redundant(std::vector<typename Ids::ClassId> set,
                                                    const CoverSearchInput<Ids>& input) {
  std::vector<u32> raw = raw_ids(set);
  std::sort(raw.begin(), raw.end());
  raw.erase(std::unique(raw.begin(), raw.end()), raw.end());
  const Classes in = classes_of(input);
  const CellMasks masks(in.class_cells, in.cell_count);
  RedundancyScratch scratch(in, masks);
  return as_ids<typename Ids::ClassId>(remove_redundant(raw, masks, scratch));
}

template <class Ids>
std::vector<std::vector<typename Ids::ClassId>> candidate_covers(const CoverSearchInput<Ids>& input) {
  const Classes in = classes_of(input);
  const RankedNeighbours ranked(in, input.relations);
  std::vector<std::vector<typename Ids::ClassId>> out;
  for (const std::vector<u32>& set : candidate_covers_raw(in, ranked)) out.push_back(as_ids<typename Ids::ClassId>(set));
  return out;
}

template std::vector<std::vector<SheetId>> candidate_covers(const CoverSearchInput<SheetIds>&);
template std::vector<std::vector<ChordId>> candidate_covers(const CoverSearchInput<ChordIds>&);
template std::vector<SheetId> remove_redundant(std::vector<SheetId>, const CoverSearchInput<SheetIds>&);
template std::vector<ChordId> remove_redundant(std::vector<ChordId>, const CoverSearchInput<ChordIds>&);

}  // namespace hexproof
