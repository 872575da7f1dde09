#include "reference/sheets/sheet_decomposition.h"

#include <algorithm>

using namespace hexproof::detail;

namespace hexproof {

template <class Ids>
ClassDecomposition<Ids>::ClassDecomposition(const CellComplexView& complex, MetricProfile profile)
    : profile_(profile), sheets_(Classes::build(complex)) {
  const std::size_t ns = sheets_.sheet_count(), nc = complex.cell_count, np = complex.side_count;
  constexpr std::uint32_t kOutside = CellComplexView::kOutside;
  for (std::uint32_t s = 0; s < ns; ++s) {
    for (std::uint32_t c : sheets_.components(ClassId(s)).raw()) components_.push_row_item(c);
    components_.close_row();
  }
  // Components across each patch (one or two), and component neighbours through patches.
  patch_components_ = Csr<std::uint32_t>::build(np, [&](auto emit) {
    for (std::uint32_t p = 0; p < np; ++p) {
      const auto sides = complex.side_cells[p];
      emit(p, sides[0]);
      if (sides[1] != kOutside && sides[1] != sides[0]) emit(p, sides[1]);
    }
  });
  component_neighbours_ = Csr<std::uint32_t>::build(nc, [&](auto emit) {
    for (std::uint32_t p = 0; p < np; ++p) {
      const auto sides = complex.side_cells[p];
      if (sides[1] == kOutside || sides[1] == sides[0]) continue;
      emit(sides[0], sides[1]);
      emit(sides[1], sides[0]);
    }
  });
  std::vector<std::uint8_t> weak(np, 0);
  if (profile_ == MetricProfile::kPaper) {
    for (std::uint32_t s = 0; s < ns; ++s) {
      for (std::uint32_t p : sheets_.side_patches(ClassId(s)).raw()) sides_.push_row_item(p);
      sides_.close_row();
    }
  } else {
    std::vector<std::uint32_t> scratch;
    for (std::uint32_t s = 0; s < ns; ++s) {
      const auto comps = sheets_.components(ClassId(s)).raw();
      scratch.clear();
      for (std::uint32_t c : comps) {
        for (std::uint32_t p : complex.cell_sides[c]) {
          const auto sides = complex.side_cells[p];
          const bool boundary = sides[1] == kOutside;
          const std::uint32_t other = sides[0] == c ? sides[1] : sides[0];
          if (boundary || !std::binary_search(comps.begin(), comps.end(), other)) scratch.push_back(p);
        }
      }
      std::sort(scratch.begin(), scratch.end());
      scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
      for (std::uint32_t p : scratch) sides_.push_row_item(p);
      sides_.close_row();
    }
    for (std::uint32_t p = 0; p < np; ++p) weak[p] = complex.side_cells[p][1] == kOutside;
  }
  MatrixInput<Ids> input{Relations::build(components_, sides_, component_neighbours_, weak), components_, sides_,
                         patch_components_, {}, {}};
  for (std::uint32_t s = 0; s < ns; ++s) {
    input.i2.push_back(sheets_.i2(ClassId(s)));
    input.i3.push_back(sheets_.i3(ClassId(s)));
  }
  matrix_.emplace(std::move(input), profile_);
  const CoverSearchInput<Ids> search{
      components_, nc, matrix_->relations(),
      profile_ == MetricProfile::kPaper ? RedundancyOrder::kSmallestFirst : RedundancyOrder::kLargestFirst};
  main_ = select_main(*matrix_, search, /*include_all_set=*/profile_ == MetricProfile::kXu2018Code);
}

template class ClassDecomposition<SheetIds>;
template class ClassDecomposition<ChordIds>;

}  // namespace hexproof
