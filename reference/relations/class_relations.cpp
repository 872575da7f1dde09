#include "reference/relations/class_relations.h"

#include <algorithm>

#include "reference/common/union_find.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using u32 = std::uint32_t;

// (a, b, item) triples from every item listed by two or more classes.
std::vector<std::array<u32, 3>> pairs_sharing(const Csr<u32>& class_items) {
  std::size_t max_item = 0;
  for (u32 x : class_items.items) max_item = std::max<std::size_t>(max_item, x + 1);
  const Csr<u32> holders = Csr<u32>::build(max_item, [&](auto emit) {
    for (u32 c = 0; c < class_items.size(); ++c) {
      for (u32 x : class_items[c]) emit(x, c);
    }
  });
  std::vector<std::array<u32, 3>> out;
  for (u32 x = 0; x < holders.size(); ++x) {
    const auto h = holders[x];
    for (std::size_t i = 0; i < h.size(); ++i) {
      for (std::size_t j = i + 1; j < h.size(); ++j) {
        if (h[i] != h[j]) out.push_back({std::min(h[i], h[j]), std::max(h[i], h[j]), x});
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

const char* relation_kind_name(RelationKind k) {
  switch (k) {
    case RelationKind::kAdjacent:
      return "adjacent";
    case RelationKind::kIntersecting:
      return "intersecting";
    case RelationKind::kHybrid:
      return "hybrid";
  }
  return "adjacent";
}

template <class Ids>
std::uint32_t ClassRelations<Ids>::find(ClassId a, ClassId b) const {
  if (a == b || a.value >= neighbours_.size()) return kNone;
  const auto n = neighbours_[a.value];
  const auto it = std::lower_bound(n.begin(), n.end(), b.value);
  if (it == n.end() || *it != b.value) return kNone;
  return neighbour_relation_[a.value][static_cast<std::size_t>(it - n.begin())];
}

template <class Ids>
ClassRelations<Ids> ClassRelations<Ids>::build(const Csr<u32>& class_cells, const Csr<u32>& class_sides,
                                               const Csr<u32>& cell_neighbours,
                                               const std::vector<std::uint8_t>& weak_sides) {
  const auto by_cell = pairs_sharing(class_cells);
  const auto by_side = pairs_sharing(class_sides);
  // Merge the two sorted triple lists into one relation per (a, b).
  ClassRelations r;
  std::size_t i = 0, j = 0;
  std::vector<u32> cells, sides;
  auto key = [](const std::array<u32, 3>& t) { return std::pair{t[0], t[1]}; };
  while (i < by_cell.size() || j < by_side.size()) {
    std::pair<u32, u32> k;
    if (j == by_side.size() || (i < by_cell.size() && key(by_cell[i]) <= key(by_side[j]))) {
      k = key(by_cell[i]);
    } else {
      k = key(by_side[j]);
    }
    cells.clear();
    sides.clear();
    while (i < by_cell.size() && key(by_cell[i]) == k) cells.push_back(by_cell[i++][2]);
    while (j < by_side.size() && key(by_side[j]) == k) sides.push_back(by_side[j++][2]);
    const bool strong_side =
        std::any_of(sides.begin(), sides.end(), [&](u32 x) { return x >= weak_sides.size() || !weak_sides[x]; });
    if (cells.empty() && !strong_side) continue;  // only weak sides in common: no relation
    Relation rel;
    rel.a = ClassId(k.first);
    rel.b = ClassId(k.second);
    rel.shared_cells = static_cast<u32>(cells.size());
    rel.shared_sides = static_cast<u32>(sides.size());
    rel.kind = cells.empty()  ? RelationKind::kAdjacent
               : !strong_side ? RelationKind::kIntersecting
                              : RelationKind::kHybrid;
    // Groups: shared cells joined through neighbouring shared cells.
    if (!cells.empty()) {
      UnionFind uf(cells.size());
      for (std::size_t x = 0; x < cells.size(); ++x) {
        for (u32 n : cell_neighbours[cells[x]]) {
          const auto it = std::lower_bound(cells.begin(), cells.end(), n);
          if (it != cells.end() && *it == n) uf.unite(static_cast<u32>(x), static_cast<u32>(it - cells.begin()));
        }
      }
      for (std::size_t x = 0; x < cells.size(); ++x) rel.groups += uf.find(static_cast<u32>(x)) == x;
    }
    r.list_.push_back(rel);
    for (u32 x : cells) r.shared_cell_items_.push_row_item(x);
    r.shared_cell_items_.close_row();
    for (u32 x : sides) r.shared_side_items_.push_row_item(x);
    r.shared_side_items_.close_row();
  }
  const std::size_t n = class_cells.size();
  r.neighbours_ = Csr<u32>::build(n, [&](auto emit) {
    for (const Relation& rel : r.list_) {
      emit(rel.a.value, rel.b.value);
      emit(rel.b.value, rel.a.value);
    }
  });
  // Same emission order, so items line up with `neighbours` (rows sorted since list is).
  r.neighbour_relation_ = Csr<u32>::build(n, [&](auto emit) {
    for (u32 x = 0; x < r.list_.size(); ++x) {
      emit(r.list_[x].a.value, x);
      emit(r.list_[x].b.value, x);
    }
  });
  return r;
}

template class ClassRelations<SheetIds>;
template class ClassRelations<ChordIds>;

}  // namespace hexproof
