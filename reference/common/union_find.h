// Disjoint sets over 0..n-1 with path halving and union by index (the smaller root wins), so
// that every class is represented by its smallest element: the canonical id we number by.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "reference/mesh/ids.h"

namespace hexproof::detail {

class UnionFind {
 public:
  UnionFind() = default;
  explicit UnionFind(std::size_t n) { reset(n); }
  // Back to n singletons, keeping the storage: the validators reuse one for every vertex star.
  void reset(std::size_t n) {
    parent_.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
    classes_ = n;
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
    --classes_;
    if (a < b) {
      parent_[b] = a;
    } else {
      parent_[a] = b;
    }
    return true;
  }
  std::size_t size() const { return parent_.size(); }
  // The number of classes.
  std::size_t classes() const { return classes_; }

  // Dense class ids 0..k-1 numbered by each class's smallest member; `member` filters which
  // elements take part (others get kNone). Returns k.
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

  // dense_ids written over the parent array itself and moved out into `id_of`, for a large
  // union-find (no second array of n ids); the union-find is empty afterwards. Requires each
  // class's smallest element to be a member when any of its elements is one (true when
  // non-members are never united); throws std::logic_error otherwise.
  template <class Member>
  std::uint32_t take_dense_ids(std::vector<std::uint32_t>& id_of, Member member) {
    // Every parent is below its child (the smaller root wins, and path halving only moves a
    // parent lower), so one increasing pass meets each element's parent first, already
    // replaced by its class id.
    std::uint32_t next = 0;
    for (std::uint32_t i = 0; i < parent_.size(); ++i) {
      const std::uint32_t p = parent_[i];
      if (p == i) {
        parent_[i] = member(i) ? next++ : kNone;
        continue;
      }
      parent_[i] = parent_[p];
      if (parent_[i] == kNone && member(i))
        throw std::logic_error("UnionFind::take_dense_ids: a class's smallest element is not a member");
    }
    for (std::uint32_t i = 0; i < parent_.size(); ++i) {
      if (!member(i)) parent_[i] = kNone;
    }
    id_of = std::move(parent_);
    parent_ = {};
    classes_ = 0;
    return next;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::size_t classes_ = 0;
};

}  // namespace hexproof::detail
