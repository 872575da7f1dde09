#include "reference/sheets/base_complex_sheets.h"

#include <algorithm>

#include "reference/common/parallel_chunks.h"

using namespace hexproof::detail;

namespace hexproof {

template <class Ids>
BlockClasses<Ids> BlockClasses<Ids>::build(const CellComplexView& complex) {
  BlockClasses out;
  const std::size_t nc = complex.cell_count;
  out.classes_ = parallel_classes(complex.element_count, 3 * nc, [&](std::size_t slot, auto emit) {
    for (std::uint32_t l : complex.direction_elements[slot]) emit(l);
  });
  const std::uint32_t ns = out.classes_.class_count;
  out.i2_.assign(ns, 0);
  out.i3_.assign(ns, 0);
  out.visits_.offsets.reserve(ns + 1);
  out.visits_.items.reserve(out.classes_.class_slots.total());
  out.components_.offsets.reserve(ns + 1);
  out.components_.items.reserve(out.classes_.class_slots.total());
  for (std::uint32_t s = 0; s < ns; ++s) {
    // Slots are increasing, so the slots of one component are adjacent.
    const auto slots = out.classes_.class_slots[s];
    for (std::size_t i = 0; i < slots.size();) {
      std::size_t j = i;
      while (j < slots.size() && slots[j] / 3 == slots[i] / 3) ++j;
      const auto m = static_cast<std::uint32_t>(j - i);
      out.visits_.push_row_item({CellId(slots[i] / 3), m});
      out.components_.push_row_item(slots[i] / 3);
      out.i2_[s] += m == 2;
      out.i3_[s] += m == 3;
      i = j;
    }
    out.visits_.close_row();
    out.components_.close_row();
  }
  // The side patches, the costly part (every side of every cell, every element of the side),
  // per chunk of classes in parallel.
  out.side_patches_ = parallel_unique_rows(ns, 16, [&](std::size_t s, std::vector<std::uint32_t>& items) {
    for (std::uint32_t c : out.components_[s]) {
      for (std::uint32_t p : complex.cell_sides[c]) {
        bool touches = false;
        complex.each_side_element(p, [&](std::uint32_t l) { touches |= out.classes_.class_of_element[l] == s; });
        if (!touches) items.push_back(p);
      }
    }
  });
  return out;
}

template class BlockClasses<SheetIds>;
template class BlockClasses<ChordIds>;

}  // namespace hexproof
