#include "properties/cover_rederived.h"

#include <algorithm>
#include <deque>
#include <numeric>
#include <utility>

using namespace hexproof::detail;

namespace hexproof::properties {
namespace {

using u32 = std::uint32_t;
using Set = std::vector<u32>;

std::string list(const Set& s) {
  std::string out = "{";
  for (std::size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "}";
}

// One walk's state. The relation graph is rebuilt from the relation list (not from the
// decomposition's neighbour lists), as (neighbour, shared components) pairs.
class Walker {
 public:
  template <class Decomposition>
  explicit Walker(const Decomposition& d) : comps_(d.sheet_components()), adj_(comps_.size()) {
    for (const auto& r : d.relations().list()) {
      adj_[r.a.value].push_back({r.b.value, r.shared_cells});
      adj_[r.b.value].push_back({r.a.value, r.shared_cells});
    }
    u32 cells = 0;
    for (u32 c : comps_.items) cells = std::max(cells, c + 1);
    coverable_.assign(cells, 0);
    for (u32 c : comps_.items) coverable_[c] = 1;
  }

  Set depth_first(u32 start) {
    begin(start);
    std::vector<u32> stack = {start};
    while (left_ > 0) {
      if (stack.empty()) {
        if (!restart(stack)) break;
        continue;
      }
      const Set& next = best(stack.back());
      if (next.empty()) {
        stack.pop_back();
      } else {
        take(next[0]);
        stack.push_back(next[0]);
      }
    }
    return set_;
  }

  Set breadth_first(u32 start) {
    begin(start);
    std::deque<u32> queue = {start};
    while (left_ > 0) {
      if (queue.empty()) {
        std::vector<u32> restarted;
        if (!restart(restarted)) break;
        queue.push_back(restarted[0]);
        continue;
      }
      const u32 cur = queue.front();
      queue.pop_front();
      for (u32 n : best(cur)) {
        take(n);
        queue.push_back(n);
        if (left_ == 0) break;
      }
    }
    return set_;
  }

 private:
  void begin(u32 start) {
    taken_.assign(comps_.size(), 0);
    covered_.assign(coverable_.size(), 0);
    left_ = static_cast<std::size_t>(std::count(coverable_.begin(), coverable_.end(), 1));
    set_.clear();
    cursor_ = 0;
    take(start);
  }
  void take(u32 s) {
    taken_[s] = 1;
    set_.push_back(s);
    for (u32 c : comps_[s]) {
      if (!covered_[c]) {
        covered_[c] = 1;
        --left_;
      }
    }
  }
  // The lowest id sheet that covers an uncovered component, taken and pushed. Sheets below the
  // cursor cover nothing new, and coverage only grows, so the scan resumes there.
  bool restart(std::vector<u32>& into) {
    for (; cursor_ < comps_.size(); ++cursor_) {
      const auto c = comps_[cursor_];
      if (std::any_of(c.begin(), c.end(), [&](u32 x) { return !covered_[x]; })) {
        take(cursor_);
        into.push_back(cursor_);
        return true;
      }
    }
    return false;
  }
  // Untaken neighbours sharing the fewest components with `cur`, best first: more components,
  // then lower id.
  const Set& best(u32 cur) {
    u32 fewest = 0xFFFFFFFFu;
    for (const auto& [n, shared] : adj_[cur]) {
      if (!taken_[n]) fewest = std::min(fewest, shared);
    }
    Set& out = best_;
    out.clear();
    for (const auto& [n, shared] : adj_[cur]) {
      if (!taken_[n] && shared == fewest) out.push_back(n);
    }
    std::sort(out.begin(), out.end(), [&](u32 a, u32 b) {
      if (comps_[a].size() != comps_[b].size()) return comps_[a].size() > comps_[b].size();
      return a < b;
    });
    return out;
  }

  const Csr<u32>& comps_;
  std::vector<std::vector<std::pair<u32, u32>>> adj_;
  std::vector<std::uint8_t> coverable_, taken_, covered_;
  std::size_t left_ = 0;
  u32 cursor_ = 0;
  Set set_, best_;
};

// Drops, in the profile's order (paper: smallest sheet first; xu2018-code: largest first; equal
// sizes: higher id first), each sheet whose components all lie in another sheet still kept.
template <class Decomposition>
Set without_redundant(const Set& set, const Decomposition& d) {
  const Csr<u32>& comps = d.sheet_components();
  const bool largest_first = d.profile() == MetricProfile::kXu2018Code;
  std::vector<u32> count;
  for (u32 s : set) {
    for (u32 c : comps[s]) {
      if (c >= count.size()) count.resize(c + 1, 0);
      ++count[c];
    }
  }
  Set order = set;
  std::sort(order.begin(), order.end(), [&](u32 a, u32 b) {
    if (comps[a].size() != comps[b].size()) return largest_first == (comps[a].size() > comps[b].size());
    return a > b;
  });
  Set kept;
  for (u32 s : order) {
    const auto c = comps[s];
    if (std::all_of(c.begin(), c.end(), [&](u32 x) { return count[x] >= 2; })) {
      for (u32 x : c) --count[x];
    } else {
      kept.push_back(s);
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// The candidate covers as raw class ids.
template <class Ids>
std::vector<Set> raw_candidate_covers(const ClassDecomposition<Ids>& d) {
  std::vector<Set> found;
  Walker walker(d);
  const auto add = [&](Set s) {
    s = without_redundant(s, d);
    if (std::find(found.begin(), found.end(), s) == found.end()) found.push_back(std::move(s));
  };
  for (u32 start = 0; start < d.sheet_components().size(); ++start) {
    add(walker.depth_first(start));
    add(walker.breadth_first(start));
  }
  return found;
}

template <class Id>
std::vector<Id> typed(const Set& s) {
  std::vector<Id> out;
  out.reserve(s.size());
  for (u32 c : s) out.emplace_back(c);
  return out;
}

}  // namespace

template <class Ids>
std::vector<std::vector<typename Ids::ClassId>> rederived_candidate_covers(const ClassDecomposition<Ids>& d) {
  std::vector<std::vector<typename Ids::ClassId>> out;
  for (const Set& s : raw_candidate_covers(d)) out.push_back(typed<typename Ids::ClassId>(s));
  return out;
}

template <class Ids>
std::string main_sheets_rederived(const ClassDecomposition<Ids>& d) {
  using ClassId = typename Ids::ClassId;
  std::vector<Set> candidates = raw_candidate_covers(d);
  Set all(d.sheet_components().size());
  std::iota(all.begin(), all.end(), 0u);
  // The released code's profile also ranks the set of every sheet (empty when there is none).
  if (d.profile() == MetricProfile::kXu2018Code &&
      std::find(candidates.begin(), candidates.end(), all) == candidates.end())
    candidates.push_back(all);
  std::vector<std::pair<double, Set>> ranked;
  ranked.reserve(candidates.size());
  for (Set& c : candidates) ranked.emplace_back(d.matrix().score(typed<ClassId>(c)), std::move(c));
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    if (a.second.size() != b.second.size()) return a.second.size() < b.second.size();
    return a.second < b.second;
  });
  const auto& m = d.main();
  const Set expected = ranked.empty() ? Set{} : ranked.front().second;
  const Set main = raw_ids(m.main);
  if (main != expected) return "main sheets " + list(main) + ", the documented walk and ranking give " + list(expected);
  if (m.candidate_count != ranked.size())
    return std::to_string(m.candidate_count) + " candidate covers, the documented walks give " +
           std::to_string(ranked.size());
  for (std::size_t i = 0; i < m.top.size() && i < ranked.size(); ++i) {
    const Set members = raw_ids(m.top[i].members);
    if (members != ranked[i].second)
      return "candidate " + std::to_string(i) + " is " + list(members) + ", the documented ranking gives " +
             list(ranked[i].second);
  }
  return {};
}

template std::vector<std::vector<SheetId>> rederived_candidate_covers(const SheetDecomposition& d);
template std::vector<std::vector<ChordId>> rederived_candidate_covers(const ChordDecomposition& d);
template std::string main_sheets_rederived(const SheetDecomposition& d);
template std::string main_sheets_rederived(const ChordDecomposition& d);

}  // namespace hexproof::properties
