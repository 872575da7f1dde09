// Strong id types: mixing a face id with an edge id is this domain's commonest bug, so public
// signatures take these instead of raw integers. Inside hot loops use `.value` directly.
#pragma once

#include <compare>
#include <cstdint>
#include <limits>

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

using VertexId = StrongId<struct VertexTag>;
using EdgeId = StrongId<struct EdgeTag>;
using FaceId = StrongId<struct FaceTag>;
using HexId = StrongId<struct HexTag>;

}  // namespace hexproof
