// Disjoint sets over 0..n-1 with path halving and union by index (the smaller root wins), so
// that every class is represented by its smallest element: the canonical id we number by.
#pragma once

#include <cstdint>
#include <vector>

namespace hexproof::detail {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  // Returns true when a and b were in different classes.
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b) {
      parent_[b] = a;
    } else {
      parent_[a] = b;
    }
    return true;
  }
  std::size_t size() const { return parent_.size(); }

  // Dense class ids 0..k-1 numbered by each class's smallest member; `member` filters which
  // elements take part (others get kNone). Returns k.
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  template <class Member>
  std::uint32_t dense_ids(std::vector<std::uint32_t>& id_of, Member member) {
    id_of.assign(parent_.size(), kNone);
    std::uint32_t next = 0;
    for (std::uint32_t i = 0; i < parent_.size(); ++i) {
      if (!member(i)) continue;
      const std::uint32_t r = find(i);
      // The root (the class's smallest element) holds the class id while numbering; classes
      // are met in the order of their smallest member.
      if (id_of[r] == kNone) id_of[r] = next++;
      id_of[i] = id_of[r];
    }
    // A root that is not itself a member only held its class's id: clear it.
    for (std::uint32_t i = 0; i < parent_.size(); ++i) {
      if (!member(i)) id_of[i] = kNone;
    }
    return next;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace hexproof::detail
