// The id spaces of one class decomposition, and the integers of a list of ids. Apart from
// ids.h, which nearly every file includes, so that the classes' machinery can grow without
// rebuilding the whole tree.
#pragma once

#include <cstdint>
#include <ranges>
#include <vector>

#include "reference/mesh/ids.h"

namespace hexproof {

// The id spaces of one class decomposition (BlockClasses, ClassRelations, ComplexityMatrix,
// MainSelection): the classes, the cells they visit, the elements they are classes of, and the
// sides that bound the cells.
template <class Class, class Cell, class Element, class Side>
struct ClassIds {
  using ClassId = Class;
  using CellId = Cell;
  using ElementId = Element;
  using SideId = Side;
};
// Sheets: classes of base-complex links in components, bounded by patches.
using SheetIds = ClassIds<SheetId, ComponentId, LinkId, PatchId>;
// Chords: classes of 2D links in 2D components, whose sides are the 2D links themselves.
using ChordIds = ClassIds<ChordId, QuadComponentId, QuadLinkId, QuadLinkId>;

// The integers of a range of ids, for writers and formats that take plain numbers.
template <std::ranges::input_range R>
std::vector<std::uint32_t> raw_ids(const R& ids) {
  std::vector<std::uint32_t> out;
  if constexpr (std::ranges::sized_range<R>) out.reserve(std::ranges::size(ids));
  for (const auto id : ids) out.push_back(id.value);
  return out;
}

}  // namespace hexproof
