// Disjoint sets that also keep each element's parity relative to its root, to decide whether a
// set of "same / opposite" relations can be met (orientations chosen consistently). Union by
// index (the smaller root wins) with full path compression, so, as in UnionFind, every class
// is represented by its smallest element and every parent is below its child.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "reference/common/union_find.h"

namespace hexproof::detail {

class ParityUnionFind {
 public:
  explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }
  // The root of x and the parity of x relative to it.
  std::pair<std::uint32_t, std::uint8_t> find(std::uint32_t x) {
    std::uint8_t p = 0;
    std::uint32_t r = x;
    while (parent_[r] != r) {
      p ^= parity_[r];
      r = parent_[r];
    }
    // Compress the path, keeping parities relative to the root.
    std::uint8_t q = p;
    while (parent_[x] != r) {
      const std::uint32_t next = parent_[x];
      const std::uint8_t px = parity_[x];
      parent_[x] = r;
      parity_[x] = q;
      q ^= px;
      x = next;
    }
    return {r, p};
  }
  // Records parity(a) ^ parity(b) == rel; returns false on a contradiction (nothing changes).
  bool unite(std::uint32_t a, std::uint32_t b, std::uint8_t rel) {
    auto [ra, pa] = find(a);
    auto [rb, pb] = find(b);
    if (ra == rb) return (pa ^ pb) == rel;
    if (rb < ra) std::swap(ra, rb);
    parent_[rb] = ra;
    parity_[rb] = pa ^ pb ^ rel;
    return true;
  }
  // Dense class ids 0..k-1 in the order of each class's smallest element, written over the
  // parent array and moved out into `id_of` (no second array of n ids); returns k. The
  // union-find is empty afterwards.
  std::uint32_t take_dense_ids(std::vector<std::uint32_t>& id_of) {
    std::uint32_t next = 0;
    number_classes_in_place(parent_, [&](std::uint32_t) { return next++; });
    id_of = std::move(parent_);
    parent_ = {};
    parity_ = {};
    return next;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint8_t> parity_;
};

}  // namespace hexproof::detail
