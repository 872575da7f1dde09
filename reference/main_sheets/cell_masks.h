// The cells of every class as a sparse bitset: per class, the 64-cell words it touches and a
// mask per word. Cell ids of one class cluster (a sheet's components, a chord's 2D
// components), so a class has several times fewer words than cells, and the cover walks add,
// test and count whole words at a time.
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"

namespace hexproof::detail {

struct CellMasks {
  // `class_cells`: per class, cell ids below `cell_count` (increasing ids give the fewest words);
  // throws UsageError for a cell id not below it.
  CellMasks(const Csr<std::uint32_t>& class_cells, std::size_t cell_count);

  std::size_t class_count() const { return offsets.size() - 1; }
  std::span<const std::uint32_t> words(std::uint32_t c) const {
    return {word.data() + offsets[c], word.data() + offsets[c + 1]};
  }
  std::span<const std::uint64_t> masks(std::uint32_t c) const {
    return {mask.data() + offsets[c], mask.data() + offsets[c + 1]};
  }

  std::size_t word_count = 0;      // words of a bitset over all cells
  std::uint32_t max_classes = 0;   // the most classes listing one cell
  std::size_t coverable_words = 0;  // words holding a cell listed by some class
  std::vector<std::uint32_t> offsets{0}, word;
  std::vector<std::uint64_t> mask;
  std::vector<std::uint64_t> coverable_mask;  // per word, the cells listed by some class
};

// A count per cell kept bit-sliced (plane p holds bit p of every cell's count), so adding or
// removing a class is a few word operations per word it touches.
class SlicedCounts {
 public:
  // Counts up to `max_count` without overflow.
  SlicedCounts(std::size_t word_count, std::uint32_t max_count);
  void add(const CellMasks& m, std::uint32_t c);
  void remove(const CellMasks& m, std::uint32_t c);
  // Whether every cell of class c has a count of at least 2.
  bool all_at_least_two(const CellMasks& m, std::uint32_t c) const;
  void clear();

 private:
  std::size_t words_;
  std::size_t planes_;
  std::vector<std::uint64_t> bits_;  // plane-major: bits_[p * words_ + w]
};

}  // namespace hexproof::detail
