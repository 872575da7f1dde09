// A map from the ids 0..size-1 to 32-bit values where most ids have none (kNone): one bit per
// id, a running count per 64 ids and the values of the ids that have one. On a mesh whose
// singular curves or base-complex links are a few edges, 0.2 bytes per edge instead of the 4 of
// a dense array; a lookup is one bit test and one popcount.
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/mesh/ids.h"

namespace hexproof::detail {

class SparseIdMap {
 public:
  SparseIdMap() = default;

  // The same map as `dense`, whose kNone entries are the ids without a value.
  static SparseIdMap from_dense(std::span<const std::uint32_t> dense) {
    SparseIdMap m;
    m.size_ = dense.size();
    const std::size_t words = (dense.size() + 63) / 64;
    m.bits_.assign(words, 0);
    m.rank_.assign(words, 0);
    for (std::size_t i = 0; i < dense.size(); ++i) {
      if (i % 64 == 0) m.rank_[i / 64] = static_cast<std::uint32_t>(m.values_.size());
      if (dense[i] == kNone) continue;
      m.bits_[i / 64] |= std::uint64_t{1} << (i % 64);
      m.values_.push_back(dense[i]);
    }
    m.values_.shrink_to_fit();
    return m;
  }

  // The map over ids 0..size-1 in which ids[k] (strictly increasing, below size) has values[k]
  // and no other id has a value: built without a dense array.
  static SparseIdMap from_sorted(std::size_t size, std::span<const std::uint32_t> ids,
                                 std::span<const std::uint32_t> values) {
    SparseIdMap m;
    m.size_ = size;
    const std::size_t words = (size + 63) / 64;
    m.bits_.assign(words, 0);
    m.rank_.assign(words, 0);
    for (const std::uint32_t id : ids) m.bits_[id / 64] |= std::uint64_t{1} << (id % 64);
    std::uint32_t running = 0;
    for (std::size_t w = 0; w < words; ++w) {
      m.rank_[w] = running;
      running += static_cast<std::uint32_t>(std::popcount(m.bits_[w]));
    }
    m.values_.assign(values.begin(), values.end());
    return m;
  }

  std::size_t size() const { return size_; }
  // How many ids have a value.
  std::size_t count() const { return values_.size(); }
  bool contains(std::size_t id) const { return ((bits_[id / 64] >> (id % 64)) & 1U) != 0; }
  // The value of `id`, kNone when it has none; id < size().
  std::uint32_t operator[](std::size_t id) const {
    const std::uint64_t word = bits_[id / 64];
    const std::uint64_t below = word & ((std::uint64_t{1} << (id % 64)) - 1);
    if (((word >> (id % 64)) & 1U) == 0) return kNone;
    return values_[rank_[id / 64] + static_cast<std::size_t>(std::popcount(below))];
  }

 private:
  std::size_t size_ = 0;
  std::vector<std::uint64_t> bits_;    // bit i % 64 of word i / 64: id i has a value
  std::vector<std::uint32_t> rank_;    // per word: the values of the ids before it
  std::vector<std::uint32_t> values_;  // in id order
};

}  // namespace hexproof::detail
