// The cover search (ranked neighbour rows, word-wise coverage, bit-sliced redundancy counts)
// against a plain transcription of its rules: per-cell counts, a rescan of the neighbour row
// at every step, a sort per redundancy pass.
#include "reference/main_sheets/cover_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <deque>
#include <set>

#include "generators/random.h"
#include "reference/main_sheets/cell_masks.h"

using namespace hexproof::detail;

using namespace hexproof::generators;

namespace hexproof {
namespace {

using u32 = std::uint32_t;

using Input = CoverSearchInput<SheetIds>;

struct Decomposition {
  Csr<u32> cells;
  std::size_t cell_count = 0;
  SheetRelations relations;
  Input input() const { return {cells, cell_count, relations, RedundancyOrder::kSmallestFirst}; }
};

// The search's sets as integers, for comparing with the plain transcription.
std::vector<std::vector<u32>> raw_sets(const std::vector<std::vector<SheetId>>& sets) {
  std::vector<std::vector<u32>> out;
  out.reserve(sets.size());
  for (const auto& s : sets) out.push_back(raw_ids(s));
  return out;
}

// Random classes over `cell_count` cells, each cell in 1..max_per_cell classes (some cells
// in none), cells clustered in runs so that masks hold several cells per word.
Decomposition random_decomposition(std::uint64_t seed, u32 classes, std::size_t cell_count, u32 max_per_cell) {
  SplitMix64 rng(seed);
  std::vector<std::set<u32>> rows(classes);
  for (u32 cell = 0; cell < cell_count; ++cell) {
    if (rng.below(10) == 0) continue;  // uncoverable
    const u32 k = 1 + static_cast<u32>(rng.below(max_per_cell));
    const u32 base = static_cast<u32>(rng.below(classes));
    for (u32 j = 0; j < k; ++j) rows[(base + j * (1 + cell / 40)) % classes].insert(cell);
  }
  Decomposition d;
  d.cell_count = cell_count;
  for (const auto& r : rows) {
    for (u32 c : r) d.cells.push_row_item(c);
    d.cells.close_row();
  }
  const Csr<u32> no_sides = Csr<u32>::build(classes, [](auto) {});
  const Csr<u32> neighbours = Csr<u32>::build(cell_count, [&](auto emit) {
    for (u32 c = 0; c + 1 < cell_count; ++c) {
      emit(c, c + 1);
      emit(c + 1, c);
    }
  });
  d.relations = SheetRelations::build(d.cells, no_sides, neighbours);
  return d;
}

// The layers of an a x b x c block of cells, one class per layer and direction (like the
// sheets of a grid): equal overlaps and sizes everywhere, so every tie-break rule matters.
Decomposition layers(u32 a, u32 b, u32 c) {
  const u32 dims[3] = {a, b, c};
  Decomposition d;
  d.cell_count = std::size_t{a} * b * c;
  for (u32 dir = 0; dir < 3; ++dir) {
    for (u32 layer = 0; layer < dims[dir]; ++layer) {
      for (u32 cell = 0; cell < d.cell_count; ++cell) {
        const u32 x[3] = {cell % a, (cell / a) % b, cell / (a * b)};
        if (x[dir] == layer) d.cells.push_row_item(cell);
      }
      d.cells.close_row();
    }
  }
  const Csr<u32> no_sides = Csr<u32>::build(d.cells.size(), [](auto) {});
  const Csr<u32> no_neighbours = Csr<u32>::build(d.cell_count, [](auto) {});
  d.relations = SheetRelations::build(d.cells, no_sides, no_neighbours);
  return d;
}

// The rules of cover_search.h, written the slow and obvious way.
class PlainSearch {
 public:
  explicit PlainSearch(const Input& in) : in_(in) {}

  std::vector<u32> walk(u32 start, bool depth_first) {
    const std::size_t n = in_.class_cells.size();
    taken_.assign(n, false);
    covered_.assign(in_.cell_count, false);
    set_.clear();
    take(start);
    std::deque<u32> open = {start};
    while (!complete()) {
      if (open.empty()) {
        for (u32 c = 0; c < n; ++c) {
          if (!taken_[c] && covers_new(c)) {
            take(c);
            open.push_back(c);
            break;
          }
        }
        continue;
      }
      if (depth_first) {
        const std::vector<u32> next = best(open.back());
        if (next.empty()) {
          open.pop_back();
        } else {
          take(next[0]);
          open.push_back(next[0]);
        }
        continue;
      }
      const u32 cur = open.front();
      open.pop_front();
      for (u32 c : best(cur)) {
        take(c);
        open.push_back(c);
        if (complete()) break;
      }
    }
    std::sort(set_.begin(), set_.end());
    return set_;
  }

  std::vector<u32> redundancy(std::vector<u32> set) const {
    std::vector<u32> count(in_.cell_count, 0);
    for (u32 c : set) {
      for (u32 cell : in_.class_cells[c]) ++count[cell];
    }
    std::vector<u32> order = set;
    std::sort(order.begin(), order.end(), [&](u32 a, u32 b) {
      const auto sa = size(a), sb = size(b);
      if (sa != sb) return in_.redundancy == RedundancyOrder::kLargestFirst ? sa > sb : sa < sb;
      return a > b;
    });
    std::set<u32> removed;
    for (u32 c : order) {
      const auto cells = in_.class_cells[c];
      if (!std::all_of(cells.begin(), cells.end(), [&](u32 cell) { return count[cell] >= 2; })) continue;
      removed.insert(c);
      for (u32 cell : cells) --count[cell];
    }
    std::erase_if(set, [&](u32 c) { return removed.count(c) > 0; });
    return set;
  }

 private:
  std::size_t size(u32 c) const { return in_.class_cells[c].size(); }
  void take(u32 c) {
    taken_[c] = true;
    set_.push_back(c);
    for (u32 cell : in_.class_cells[c]) covered_[cell] = true;
  }
  bool covers_new(u32 c) const {
    const auto cells = in_.class_cells[c];
    return std::any_of(cells.begin(), cells.end(), [&](u32 cell) { return !covered_[cell]; });
  }
  bool complete() const {
    for (u32 cell : in_.class_cells.items) {
      if (!covered_[cell]) return false;
    }
    return true;
  }
  // Untaken neighbours with the least overlap, larger first, then lower id.
  std::vector<u32> best(u32 cur) const {
    const SheetRelations& rel = in_.relations;
    std::vector<std::pair<u32, u32>> options;  // (overlap, class)
    const auto neighbours = rel.neighbours(SheetId(cur));
    const auto relations = rel.neighbour_relations(SheetId(cur));
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
      const u32 c = neighbours[k].value;
      if (!taken_[c]) options.push_back({rel.list()[relations[k]].shared_cells, c});
    }
    std::vector<u32> out;
    if (options.empty()) return out;
    const u32 least = std::min_element(options.begin(), options.end())->first;
    for (const auto& [overlap, c] : options) {
      if (overlap == least) out.push_back(c);
    }
    std::stable_sort(out.begin(), out.end(), [&](u32 a, u32 b) { return size(a) > size(b); });
    return out;
  }

  const Input& in_;
  std::vector<bool> taken_, covered_;
  std::vector<u32> set_;
};

std::vector<std::vector<u32>> plain_candidates(const Input& in) {
  PlainSearch s(in);
  std::vector<std::vector<u32>> found;
  for (u32 start = 0; start < in.class_cells.size(); ++start) {
    for (bool dfs : {true, false}) {
      std::vector<u32> c = s.redundancy(s.walk(start, dfs));
      if (std::find(found.begin(), found.end(), c) == found.end()) found.push_back(std::move(c));
    }
  }
  return found;
}

TEST(CoverSearch, MatchesThePlainRulesOnRandomDecompositions) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const u32 classes = 3 + static_cast<u32>(seed % 37);
    const Decomposition d = random_decomposition(seed, classes, 50 + 17 * seed, 1 + seed % 4);
    const Input in = d.input();
    const auto expected = plain_candidates(in);
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(raw_sets(candidate_covers(in)), expected) << "seed " << seed;
    const PlainSearch plain(in);
    std::vector<u32> all(classes);
    for (u32 c = 0; c < classes; ++c) all[c] = c;
    std::vector<SheetId> all_ids;
    for (u32 c = classes; c-- > 0;) all_ids.emplace_back(c);  // any order: taken as a set
    EXPECT_EQ(raw_ids(remove_redundant(all_ids, in)), plain.redundancy(all)) << "seed " << seed;
  }
}

TEST(CoverSearch, MatchesThePlainRulesWhereEveryChoiceIsATie) {
  for (const auto& dims : {std::array<u32, 3>{3, 3, 3}, {2, 5, 3}, {4, 4, 6}, {1, 7, 2}}) {
    const Decomposition d = layers(dims[0], dims[1], dims[2]);
    for (RedundancyOrder order : {RedundancyOrder::kSmallestFirst, RedundancyOrder::kLargestFirst}) {
      Input in = d.input();
      in.redundancy = order;
      const auto found = raw_sets(candidate_covers(in));
      EXPECT_FALSE(found.empty());
      EXPECT_EQ(found, plain_candidates(in)) << dims[0] << "x" << dims[1] << "x" << dims[2];
    }
  }
}

TEST(CellMasks, OneWordPerRunOfSixtyFourCells) {
  Csr<u32> cells;
  for (u32 c : {0u, 1u, 63u, 64u, 200u}) cells.push_row_item(c);
  cells.close_row();
  cells.close_row();  // an empty class
  cells.push_row_item(1);
  cells.close_row();
  const CellMasks m(cells, 201);
  EXPECT_EQ(m.word_count, 4u);
  ASSERT_EQ(m.words(0).size(), 3u);
  EXPECT_EQ(m.words(0)[0], 0u);
  EXPECT_EQ(m.masks(0)[0], (std::uint64_t{1} << 63) | 3u);
  EXPECT_EQ(m.words(0)[1], 1u);
  EXPECT_EQ(m.masks(0)[1], 1u);
  EXPECT_EQ(m.words(0)[2], 3u);
  EXPECT_EQ(m.masks(0)[2], std::uint64_t{1} << 8);
  EXPECT_TRUE(m.words(1).empty());
  EXPECT_EQ(m.max_classes, 2u);  // cell 1
  EXPECT_EQ(m.coverable_words, 3u);
  EXPECT_THROW(CellMasks(cells, 100), std::invalid_argument);
}

// Two planes (counts up to 3, the sheets' and chords' case) and the general case.
TEST(SlicedCounts, CountsAsPerCellCountersDo) {
  for (const u32 classes : {3u, 12u}) {
    SplitMix64 rng(7 + classes);
    const std::size_t cell_count = 300;
    Csr<u32> cells;
    for (u32 c = 0; c < classes; ++c) {
      for (u32 cell = 0; cell < cell_count; ++cell) {
        if (rng.below(3) != 0) cells.push_row_item(cell);
      }
      cells.close_row();
    }
    const CellMasks m(cells, cell_count);
    EXPECT_EQ(m.max_classes, classes);
    SlicedCounts counts(m.word_count, m.max_classes);
    std::vector<u32> plain(cell_count, 0);
    std::vector<u32> added;
    for (int step = 0; step < 200; ++step) {
      const u32 c = static_cast<u32>(rng.below(classes));
      if (!added.empty() && rng.below(2) == 0) {
        const u32 which = added.back();
        added.pop_back();
        counts.remove(m, which);
        for (u32 cell : cells[which]) --plain[cell];
      } else if (std::count(added.begin(), added.end(), c) == 0) {
        added.push_back(c);
        counts.add(m, c);
        for (u32 cell : cells[c]) ++plain[cell];
      }
      for (u32 k = 0; k < classes; ++k) {
        const auto row = cells[k];
        const bool expected = std::all_of(row.begin(), row.end(), [&](u32 cell) { return plain[cell] >= 2; });
        ASSERT_EQ(counts.all_at_least_two(m, k), expected) << classes << " classes, step " << step << " class " << k;
      }
    }
  }
}

}  // namespace
}  // namespace hexproof
