#include "reference/main_sheets/cell_masks.h"

#include <algorithm>
#include <stdexcept>

#include "reference/mesh/errors.h"

using namespace hexproof::detail;

namespace hexproof::detail {

CellMasks::CellMasks(const Csr<std::uint32_t>& class_cells, std::size_t cell_count)
    : word_count((cell_count + 63) / 64) {
  std::vector<std::uint32_t> per_cell(cell_count, 0);
  for (std::uint32_t c = 0; c < class_cells.size(); ++c) {
    const auto cells = class_cells[c];
    for (const std::uint32_t cell : cells) {
      if (cell >= cell_count) throw UsageError("CellMasks: a cell id beyond the cell count");
      ++per_cell[cell];
      const std::uint32_t w = cell / 64;
      if (offsets.back() == word.size() || word.back() != w) {
        word.push_back(w);
        mask.push_back(0);
      }
      mask.back() |= std::uint64_t{1} << (cell % 64);
    }
    offsets.push_back(static_cast<std::uint32_t>(word.size()));
  }
  coverable_mask.assign(word_count, 0);
  for (std::size_t cell = 0; cell < cell_count; ++cell) {
    max_classes = std::max(max_classes, per_cell[cell]);
    if (per_cell[cell] > 0) coverable_mask[cell / 64] |= std::uint64_t{1} << (cell % 64);
  }
  for (std::uint64_t m : coverable_mask) coverable_words += m != 0;
}

SlicedCounts::SlicedCounts(std::size_t word_count, std::uint32_t max_count)
    : words_(word_count), planes_(std::max<std::size_t>(1, std::bit_width(max_count))), bits_(planes_ * words_, 0) {}

void SlicedCounts::add(const CellMasks& m, std::uint32_t c) {
  const auto words = m.words(c);
  const auto masks = m.masks(c);
  if (planes_ == 2) {  // counts up to 3 (sheets, chords): a two-bit adder per word
    for (std::size_t i = 0; i < words.size(); ++i) {
      std::uint64_t& low = bits_[words[i]];
      bits_[words_ + words[i]] ^= low & masks[i];
      low ^= masks[i];
    }
    return;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::uint64_t carry = masks[i];
    for (std::size_t p = 0; p < planes_ && carry != 0; ++p) {
      std::uint64_t& plane = bits_[p * words_ + words[i]];
      const std::uint64_t next = plane & carry;
      plane ^= carry;
      carry = next;
    }
  }
}

void SlicedCounts::remove(const CellMasks& m, std::uint32_t c) {
  const auto words = m.words(c);
  const auto masks = m.masks(c);
  if (planes_ == 2) {
    for (std::size_t i = 0; i < words.size(); ++i) {
      std::uint64_t& low = bits_[words[i]];
      bits_[words_ + words[i]] ^= ~low & masks[i];
      low ^= masks[i];
    }
    return;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::uint64_t borrow = masks[i];
    for (std::size_t p = 0; p < planes_ && borrow != 0; ++p) {
      std::uint64_t& plane = bits_[p * words_ + words[i]];
      const std::uint64_t next = ~plane & borrow;
      plane ^= borrow;
      borrow = next;
    }
  }
}

bool SlicedCounts::all_at_least_two(const CellMasks& m, std::uint32_t c) const {
  const auto words = m.words(c);
  const auto masks = m.masks(c);
  if (planes_ == 2) {  // no cell in more than three classes: plane 1 alone says "two or more"
    const std::uint64_t* high = bits_.data() + words_;
    for (std::size_t i = 0; i < words.size(); ++i) {
      if ((masks[i] & ~high[words[i]]) != 0) return false;
    }
    return true;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::uint64_t two_or_more = 0;  // a bit set in any plane above the lowest
    for (std::size_t p = 1; p < planes_; ++p) two_or_more |= bits_[p * words_ + words[i]];
    if ((masks[i] & ~two_or_more) != 0) return false;
  }
  return true;
}

void SlicedCounts::clear() { std::fill(bits_.begin(), bits_.end(), 0); }

}  // namespace hexproof::detail
