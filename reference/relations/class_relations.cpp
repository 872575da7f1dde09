#include "reference/relations/class_relations.h"

#include <algorithm>

#include "reference/common/parallel_chunks.h"
#include "reference/common/union_find.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using u32 = std::uint32_t;

// Per item, the classes listing it (increasing, as the classes are emitted in order).
Csr<u32> holders_of(const Csr<u32>& class_items) {
  std::size_t max_item = 0;
  for (u32 x : class_items.items) max_item = std::max<std::size_t>(max_item, x + 1);
  return Csr<u32>::build(max_item, [&](auto emit) {
    for (u32 c = 0; c < class_items.size(); ++c) {
      for (u32 x : class_items[c]) emit(x, c);
    }
  });
}

// (b, item) for every item class a shares with a class b > a, sorted, each once: a's own few
// pairs sorted, in place of one sort of every pair of the decomposition.
void pairs_above(u32 a, const Csr<u32>& class_items, const Csr<u32>& holders, std::vector<std::uint64_t>& out) {
  out.clear();
  if (a >= class_items.size()) return;
  for (u32 x : class_items[a]) {
    for (u32 b : holders[x]) {
      if (b > a) out.push_back(std::uint64_t{b} << 32 | x);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

u32 pair_class(std::uint64_t p) { return static_cast<u32>(p >> 32); }
u32 pair_item(std::uint64_t p) { return static_cast<u32>(p); }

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
  const Csr<u32> cell_holders = holders_of(class_cells), side_holders = holders_of(class_sides);
  // The relations (a, b) of each class a with the classes above it, per chunk of classes in
  // parallel, joined in class order: the list sorted by (a, b).
  struct Part {
    std::vector<Relation> list;
    Csr<u32> cells, sides;
  };
  const std::size_t classes = std::max(class_cells.size(), class_sides.size());
  const auto parts = parallel_chunks<Part>(classes, 16, [&](std::size_t begin, std::size_t end) {
    Part part;
    std::vector<std::uint64_t> by_cell, by_side;
    std::vector<u32> cells, sides;
    UnionFind uf;
    for (auto a = static_cast<u32>(begin); a < end; ++a) {
      pairs_above(a, class_cells, cell_holders, by_cell);
      pairs_above(a, class_sides, side_holders, by_side);
      // Merge the two sorted pair lists into one relation per b.
      std::size_t i = 0, j = 0;
      while (i < by_cell.size() || j < by_side.size()) {
        const u32 b = j == by_side.size() || (i < by_cell.size() && pair_class(by_cell[i]) <= pair_class(by_side[j]))
                          ? pair_class(by_cell[i])
                          : pair_class(by_side[j]);
        cells.clear();
        sides.clear();
        while (i < by_cell.size() && pair_class(by_cell[i]) == b) cells.push_back(pair_item(by_cell[i++]));
        while (j < by_side.size() && pair_class(by_side[j]) == b) sides.push_back(pair_item(by_side[j++]));
        const bool strong_side =
            std::any_of(sides.begin(), sides.end(), [&](u32 x) { return x >= weak_sides.size() || !weak_sides[x]; });
        if (cells.empty() && !strong_side) continue;  // only weak sides in common: no relation
        Relation rel;
        rel.a = ClassId(a);
        rel.b = ClassId(b);
        rel.shared_cells = static_cast<u32>(cells.size());
        rel.shared_sides = static_cast<u32>(sides.size());
        rel.kind = cells.empty()  ? RelationKind::kAdjacent
                   : !strong_side ? RelationKind::kIntersecting
                                  : RelationKind::kHybrid;
        // Groups: shared cells joined through neighbouring shared cells.
        if (!cells.empty()) {
          uf.reset(cells.size());
          for (std::size_t x = 0; x < cells.size(); ++x) {
            for (u32 nb : cell_neighbours[cells[x]]) {
              const auto it = std::lower_bound(cells.begin(), cells.end(), nb);
              if (it != cells.end() && *it == nb) uf.unite(static_cast<u32>(x), static_cast<u32>(it - cells.begin()));
            }
          }
          rel.groups = static_cast<u32>(uf.classes());
        }
        part.list.push_back(rel);
        part.cells.items.insert(part.cells.items.end(), cells.begin(), cells.end());
        part.cells.close_row();
        part.sides.items.insert(part.sides.items.end(), sides.begin(), sides.end());
        part.sides.close_row();
      }
    }
    return part;
  });
  ClassRelations r;
  std::size_t count = 0;
  for (const Part& p : parts) count += p.list.size();
  r.list_.reserve(count);
  for (const Part& p : parts) r.list_.insert(r.list_.end(), p.list.begin(), p.list.end());
  r.shared_cell_items_ = join_rows(parts, [](const Part& p) -> const Csr<u32>& { return p.cells; });
  r.shared_side_items_ = join_rows(parts, [](const Part& p) -> const Csr<u32>& { return p.sides; });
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
