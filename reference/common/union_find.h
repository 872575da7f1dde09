// Disjoint sets over 0..n-1 with path halving and union by index (the smaller root wins), so
// that every class is represented by its smallest element: the canonical id we number by.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "reference/mesh/ids.h"

namespace hexproof::detail {

// Replaces a parent array whose every parent is at or below its child (a root is its own
// parent) by class ids: root_id(root) for each root, in increasing order, and the root's id for
// every other element. One increasing pass meets each element's parent first, already replaced.
template <class RootId>
void number_classes_in_place(std::vector<std::uint32_t>& parent, RootId root_id) {
  for (std::uint32_t i = 0; i < parent.size(); ++i) {
    const std::uint32_t p = parent[i];
    parent[i] = p == i ? root_id(i) : parent[p];
  }
}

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
    std::uint32_t next = 0;
    take_class_ids(id_of, [&](std::uint32_t root) { return member(root) ? next++ : kNone; });
    for (std::uint32_t i = 0; i < id_of.size(); ++i) {
      if (!member(i)) {
        id_of[i] = kNone;
      } else if (id_of[i] == kNone) {
        throw std::logic_error("UnionFind::take_dense_ids: a class's smallest element is not a member");
      }
    }
    return next;
  }

  // The class id of every element, written over the parent array and moved out into `id_of`:
  // each root (its class's smallest element) gets `root_id(root)`, called for the roots in
  // increasing order, and every other element its root's. The union-find is empty afterwards.
  // Every parent is below its child (the smaller root wins, and path halving only moves a
  // parent lower), as number_classes_in_place requires.
  template <class RootId>
  void take_class_ids(std::vector<std::uint32_t>& id_of, RootId root_id) {
    number_classes_in_place(parent_, root_id);
    id_of = std::move(parent_);
    parent_ = {};
    classes_ = 0;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::size_t classes_ = 0;
};

}  // namespace hexproof::detail
