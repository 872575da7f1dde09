// What the class machinery (base-complex sheets, dual-surface chords, their relations, matrix
// and main set) needs to know of a block-structured complex, in 3D or in 2D: cells (3D
// components or 2D components), the elements that run along each cell direction (links), and
// the sides that bound the cells (3D patches, or in 2D the links themselves).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>

#include "reference/common/csr.h"

namespace hexproof::detail {

// A view for the duration of one call: it refers to the complex's own lists, so it must not
// outlive the complex, and no stage keeps one.
struct CellComplexView {
  static constexpr std::uint32_t kOutside = 0xFFFFFFFEu;  // a side with no cell there

  std::size_t cell_count = 0;
  std::size_t element_count = 0;
  std::size_t side_count = 0;
  // Rows 3 * cell + direction: the elements running along that direction (2D cells leave the
  // third row empty).
  const Csr<std::uint32_t>& direction_elements;
  const Csr<std::uint32_t>& cell_sides;  // per cell, its sides (increasing)
  // Per side, the elements on it; none when sides are the elements themselves (2D).
  std::optional<std::reference_wrapper<const Csr<std::uint32_t>>> side_elements;
  // Per side, the cells on its two sides, smaller first; kOutside for none.
  std::span<const std::array<std::uint32_t, 2>> side_cells;

  template <class Emit>
  void each_side_element(std::uint32_t side, Emit emit) const {
    if (!side_elements) {
      emit(side);
      return;
    }
    for (std::uint32_t e : side_elements->get()[side]) emit(e);
  }
};

}  // namespace hexproof::detail
