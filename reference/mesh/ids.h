// Strong id types: mixing a face id with an edge id is this domain's commonest bug, so public
// signatures take these instead of raw integers. Inside hot loops use `.value` directly.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <ranges>
#include <span>

namespace hexproof {

// The one "no such id" value of every 32-bit id space (mesh elements, components, patches, links,
// sheets, chords, relations, classes); a default StrongId holds it.
inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

template <class Tag>
struct StrongId {
  std::uint32_t value = kNone;

  constexpr StrongId() = default;
  constexpr explicit StrongId(std::uint32_t v) : value(v) {}

  static constexpr StrongId invalid() { return StrongId(); }
  constexpr bool valid() const { return value != kNone; }
  constexpr auto operator<=>(const StrongId&) const = default;
};

// Mesh elements.
using VertexId = StrongId<struct VertexTag>;
using EdgeId = StrongId<struct EdgeTag>;
using FaceId = StrongId<struct FaceTag>;
using HexId = StrongId<struct HexTag>;

// Base complex ([Xu18] §3.1): components H_B, patches F_B, links E_B; singular curves of the
// singularity graph; sheets (of the base complex and fine ones).
using ComponentId = StrongId<struct ComponentTag>;
using PatchId = StrongId<struct PatchTag>;
using LinkId = StrongId<struct LinkTag>;
using CurveId = StrongId<struct CurveTag>;
using SheetId = StrongId<struct SheetTag>;

// The 2D base complex of a dual surface: its own components (quad patches) and links, and the
// chords (classes of parallel links) they form.
using QuadComponentId = StrongId<struct QuadComponentTag>;
using QuadLinkId = StrongId<struct QuadLinkTag>;
using ChordId = StrongId<struct ChordTag>;

// The polygon surface a dual surface is drawn as: its own vertices and edges, not the mesh's.
using SurfaceVertexId = StrongId<struct SurfaceVertexTag>;
using SurfaceEdgeId = StrongId<struct SurfaceEdgeTag>;

// The ids first, first+1, ..., last-1 of one id space, as a small view (a view_base, not a
// view_interface: clang 14 cannot check view_interface's constraints on a class still being
// defined):
// `for (FaceId f : topo.faces())`. Holds two integers, allocates nothing.
template <class Id>
class IdRange : public std::ranges::view_base {
 public:
  class iterator {
   public:
    using value_type = Id;
    using difference_type = std::ptrdiff_t;
    using iterator_category = std::forward_iterator_tag;

    constexpr iterator() = default;
    constexpr explicit iterator(std::uint32_t v) : v_(v) {}
    constexpr Id operator*() const { return Id(v_); }
    constexpr iterator& operator++() {
      ++v_;
      return *this;
    }
    constexpr iterator operator++(int) {
      iterator old = *this;
      ++v_;
      return old;
    }
    constexpr bool operator==(const iterator&) const = default;

   private:
    std::uint32_t v_ = 0;
  };

  constexpr IdRange() = default;
  constexpr IdRange(std::uint32_t first, std::uint32_t last) : first_(first), last_(last < first ? first : last) {}
  constexpr iterator begin() const { return iterator(first_); }
  constexpr iterator end() const { return iterator(last_); }
  constexpr std::size_t size() const { return last_ - first_; }
  constexpr bool empty() const { return last_ == first_; }

 private:
  std::uint32_t first_ = 0, last_ = 0;
};

// The ids 0..count-1; counts are the sizes of 32-bit id spaces (checked at load time).
template <class Id>
constexpr IdRange<Id> id_range(std::size_t count) {
  return IdRange<Id>(0, static_cast<std::uint32_t>(count));
}

// A row of raw 32-bit ids (a CSR row, say) read as ids of one kind: `for (LinkId l :
// bc.patch_links(p))`. `raw()` gives the integers back for writers and hot loops.
template <class Id>
class IdSpan : public std::ranges::view_base {
 public:
  class iterator {
   public:
    using value_type = Id;
    using difference_type = std::ptrdiff_t;
    using iterator_category = std::random_access_iterator_tag;

    constexpr iterator() = default;
    constexpr explicit iterator(const std::uint32_t* p) : p_(p) {}
    constexpr Id operator*() const { return Id(*p_); }
    constexpr Id operator[](difference_type n) const { return Id(p_[n]); }
    constexpr iterator& operator++() {
      ++p_;
      return *this;
    }
    constexpr iterator operator++(int) {
      iterator old = *this;
      ++p_;
      return old;
    }
    constexpr iterator& operator--() {
      --p_;
      return *this;
    }
    constexpr iterator operator--(int) {
      iterator old = *this;
      --p_;
      return old;
    }
    constexpr iterator& operator+=(difference_type n) {
      p_ += n;
      return *this;
    }
    constexpr iterator& operator-=(difference_type n) {
      p_ -= n;
      return *this;
    }
    friend constexpr iterator operator+(iterator it, difference_type n) { return it += n; }
    friend constexpr iterator operator+(difference_type n, iterator it) { return it += n; }
    friend constexpr iterator operator-(iterator it, difference_type n) { return it -= n; }
    friend constexpr difference_type operator-(iterator a, iterator b) { return a.p_ - b.p_; }
    constexpr auto operator<=>(const iterator&) const = default;

   private:
    const std::uint32_t* p_ = nullptr;
  };

  constexpr IdSpan() = default;
  constexpr explicit IdSpan(std::span<const std::uint32_t> raw) : raw_(raw) {}
  constexpr iterator begin() const { return iterator(raw_.data()); }
  constexpr iterator end() const { return iterator(raw_.data() + raw_.size()); }
  constexpr std::size_t size() const { return raw_.size(); }
  constexpr bool empty() const { return raw_.empty(); }
  constexpr Id operator[](std::size_t i) const { return Id(raw_[i]); }
  constexpr Id front() const { return Id(raw_.front()); }
  constexpr Id back() const { return Id(raw_.back()); }
  constexpr std::span<const std::uint32_t> raw() const { return raw_; }

 private:
  std::span<const std::uint32_t> raw_;
};

}  // namespace hexproof
