// Compressed sparse rows: offsets + items, built by counting. The one layout for every
// variable-length "list per entity" in hexproof.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace hexproof::detail {

template <class T = std::uint32_t>
struct Csr {
  std::vector<std::uint32_t> offsets{0};
  std::vector<T> items;

  std::size_t size() const { return offsets.size() - 1; }
  std::span<const T> operator[](std::size_t i) const {
    return {items.data() + offsets[i], items.data() + offsets[i + 1]};
  }
  std::size_t total() const { return items.size(); }

  // Builds rows 0..rows-1 from (row, item) pairs given by a callback `each(emit)`, with items
  // of a row in emission order. Two passes over `each`, no per-row allocation.
  template <class Each>
  static Csr build(std::size_t rows, Each each) {
    Csr c;
    c.offsets.assign(rows + 1, 0);
    each([&](std::size_t row, const T&) { ++c.offsets[row + 1]; });
    for (std::size_t r = 0; r < rows; ++r) c.offsets[r + 1] += c.offsets[r];
    c.items.resize(c.offsets[rows]);
    std::vector<std::uint32_t> cursor(c.offsets.begin(), c.offsets.end() - 1);
    each([&](std::size_t row, const T& item) { c.items[cursor[row]++] = item; });
    return c;
  }

  // Appending rows one after another (when rows are produced in order).
  void push_row_item(const T& item) { items.push_back(item); }
  void close_row() { offsets.push_back(static_cast<std::uint32_t>(items.size())); }
};

}  // namespace hexproof::detail
