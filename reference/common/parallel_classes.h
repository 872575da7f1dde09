// Classes of parallel elements: the one routine behind fine dual sheets (mesh edges parallel in
// a hex), fine dual chords (faces opposite in a hex), base-complex sheets (links parallel in a
// component) and dual-surface chords (2D links parallel in a quad component).
//
// The input is a set of slots (cell, group): each slot lists elements that are mutually
// parallel. Elements sharing a slot are in one class, closed by transitivity. A class visits a
// cell once per slot of that cell it contains, so a class that meets a cell through two or
// three of its groups self-intersects there.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/common/csr.h"
#include "reference/common/union_find.h"

namespace hexproof::detail {

struct ParallelClasses {
  static constexpr std::uint32_t kNone = UnionFind::kNone;

  std::uint32_t class_count = 0;
  std::vector<std::uint32_t> class_of_element;  // kNone for elements in no slot
  std::vector<std::uint32_t> class_of_slot;     // kNone for empty slots
  Csr<std::uint32_t> class_slots;               // slots of each class, increasing
  Csr<std::uint32_t> class_elements;            // elements of each class, increasing
};

// `slot_count` slots over `element_count` elements; `each_element(slot, emit)` calls
// emit(element) for each element of the slot. Classes are numbered by their smallest element.
// Only the numbering (class_count, class_of_element, class_of_slot): the two lists stay empty,
// for callers that never read them (the fine dual of a large mesh: 8 bytes per slot and element).
template <class EachElement>
ParallelClasses parallel_class_ids(std::size_t element_count, std::size_t slot_count, EachElement each_element) {
  UnionFind uf(element_count);
  std::vector<std::uint8_t> used(element_count, 0);
  for (std::size_t s = 0; s < slot_count; ++s) {
    std::uint32_t first = UnionFind::kNone;
    each_element(s, [&](std::uint32_t e) {
      used[e] = 1;
      if (first == UnionFind::kNone) {
        first = e;
      } else {
        uf.unite(first, e);
      }
    });
  }
  ParallelClasses out;
  out.class_count = uf.dense_ids(out.class_of_element, [&](std::uint32_t e) { return used[e] != 0; });
  out.class_of_slot.assign(slot_count, ParallelClasses::kNone);
  for (std::size_t s = 0; s < slot_count; ++s) {
    bool done = false;
    each_element(s, [&](std::uint32_t e) {
      if (!done) out.class_of_slot[s] = out.class_of_element[e];
      done = true;
    });
  }
  return out;
}

// The numbering of parallel_class_ids and each class's slots and elements.
template <class EachElement>
ParallelClasses parallel_classes(std::size_t element_count, std::size_t slot_count, EachElement each_element) {
  ParallelClasses out = parallel_class_ids(element_count, slot_count, each_element);
  out.class_slots = Csr<std::uint32_t>::build(out.class_count, [&](auto emit) {
    for (std::size_t s = 0; s < slot_count; ++s) {
      if (out.class_of_slot[s] != ParallelClasses::kNone) emit(out.class_of_slot[s], static_cast<std::uint32_t>(s));
    }
  });
  out.class_elements = Csr<std::uint32_t>::build(out.class_count, [&](auto emit) {
    for (std::size_t e = 0; e < element_count; ++e) {
      if (out.class_of_element[e] != ParallelClasses::kNone)
        emit(out.class_of_element[e], static_cast<std::uint32_t>(e));
    }
  });
  return out;
}

}  // namespace hexproof::detail
