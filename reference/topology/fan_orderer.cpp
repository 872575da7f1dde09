#include "reference/topology/fan_orderer.h"

#include <algorithm>

#include "reference/mesh/reference_cell.h"

namespace hexproof::detail {
// The keys face << 32 | (2 * slot + side) of a slot's two sides.
void FanOrderer::side_keys(FanSlot s, u32 slot, std::span<const u32> hex_faces, u64* out) {
  const u32* faces = hex_faces.data() + 6 * std::size_t{s.hex().value};
  const auto& edge_faces = cell::kEdgeFaces[s.local_edge()];
  out[0] = u64{faces[edge_faces[0]]} << 32 | (2 * slot);
  out[1] = u64{faces[edge_faces[1]]} << 32 | (2 * slot + 1);
}

bool FanOrderer::order(std::span<FanSlot> slots, std::span<const u32> hex_faces, std::span<const u32> hex_vertices,
                       bool& closed, bool& has_free_face) {
  const std::size_t k = slots.size();
  if (k > kSmallFan) return order_by_sorting(slots, hex_faces, hex_vertices, closed, has_free_face);
  std::array<u32, 2 * kSmallFan> partner;
  std::array<FanSlot, kSmallFan> order;
  const std::span<u32> partner_span(partner.data(), 2 * k);
  const Pairing pairing = pair_small(slots, hex_faces, partner_span);
  return walk(slots, hex_vertices, pairing, partner_span, std::span<FanSlot>(order.data(), k), closed, has_free_face);
}

bool FanOrderer::order_by_sorting(std::span<FanSlot> slots, std::span<const u32> hex_faces,
                                  std::span<const u32> hex_vertices, bool& closed, bool& has_free_face) {
  partner_.resize(2 * slots.size());
  order_.resize(slots.size());
  const Pairing pairing = pair_by_sorting(slots, hex_faces, partner_);
  return walk(slots, hex_vertices, pairing, partner_, order_, closed, has_free_face);
}

FanOrderer::Pairing FanOrderer::pair_by_sorting(std::span<const FanSlot> slots, std::span<const u32> hex_faces,
                                                std::span<u32> partner) {
  keys_.resize(2 * slots.size());
  for (std::size_t s = 0; s < slots.size(); ++s) side_keys(slots[s], static_cast<u32>(s), hex_faces, &keys_[2 * s]);
  std::sort(keys_.begin(), keys_.end());
  return pair_runs(keys_, partner);
}

// Insertion sort: on a few keys, cheaper than std::sort's set-up.
FanOrderer::Pairing FanOrderer::pair_small(std::span<const FanSlot> slots, std::span<const u32> hex_faces,
                                           std::span<u32> partner) {
  const std::size_t n = 2 * slots.size();
  std::array<u64, 2 * kSmallFan> keys;
  for (std::size_t s = 0; s < slots.size(); ++s) side_keys(slots[s], static_cast<u32>(s), hex_faces, &keys[2 * s]);
  for (std::size_t i = 1; i < n; ++i) {
    const u64 key = keys[i];
    std::size_t j = i;
    for (; j > 0 && keys[j - 1] > key; --j) keys[j] = keys[j - 1];
    keys[j] = key;
  }
  return pair_runs(std::span<const u64>(keys.data(), n), partner);
}

// A run of one key is a free side; of two keys, of different slots, a pair; anything else spoils
// the fan.
FanOrderer::Pairing FanOrderer::pair_runs(std::span<const u64> sorted, std::span<u32> partner) {
  std::fill(partner.begin(), partner.end(), kNone);
  auto face = [&](std::size_t i) { return static_cast<u32>(sorted[i] >> 32); };
  auto side = [&](std::size_t i) { return static_cast<u32>(sorted[i]); };
  Pairing out;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && face(j) == face(i)) ++j;
    if (j - i == 1) {
      out.add_free(side(i));
    } else if (j - i == 2 && side(i) / 2 != side(i + 1) / 2) {
      partner[side(i)] = side(i + 1);
      partner[side(i + 1)] = side(i);
    } else {
      out.ok = false;
    }
    i = j;
  }
  return out;
}

bool FanOrderer::walk(std::span<FanSlot> slots, std::span<const u32> hex_vertices, const Pairing& pairing,
                      std::span<const u32> partner, std::span<FanSlot> order, bool& closed, bool& has_free_face) {
  const std::size_t k = slots.size();
  has_free_face = pairing.free_count > 0;
  if (!pairing.ok || (pairing.free_count != 0 && pairing.free_count != 2)) return false;

  // Start and direction: counter-clockwise about smaller->larger vertex where orientation
  // allows, so that the order is canonical.
  u32 start_side_key;  // 2*slot + side of the face we leave the start slot through
  if (pairing.free_count == 0) {
    closed = true;
    start_side_key = 2 * 0 + ccw_after_side(slots[0], hex_vertices);
  } else {
    closed = false;
    // A free face that is the `before` face of its slot starts a counter-clockwise walk.
    u32 chosen = kNone;
    for (u32 end : pairing.free_ends) {
      const u32 slot = end / 2;
      const u32 side = end % 2;
      if (side != ccw_after_side(slots[slot], hex_vertices)) {
        if (chosen == kNone || slot < chosen / 2) chosen = end;
      }
    }
    if (chosen == kNone) chosen = std::min(pairing.free_ends[0], pairing.free_ends[1]);
    start_side_key = chosen ^ 1u;
  }

  // Each side has at most one partner, of another slot, so a walk can only come back to a slot
  // at its start: a cycle shorter than the fan.
  std::size_t length = 0;
  u32 current = start_side_key;
  u32 next = kNone;
  for (std::size_t step = 0; step < k; ++step) {
    const u32 slot = current / 2;
    if (step > 0 && slot == start_side_key / 2) return false;
    order[length++] = FanSlot{(slots[slot].packed & ~1u) | (current & 1u)};
    next = partner[current];
    if (next == kNone) break;  // reached the other free end
    current = next ^ 1u;       // leave the neighbour through its other face
  }
  if (length != k) return false;
  // A cycle must close on the start slot's entry face; a chain must end on a free face.
  if (closed ? next != (start_side_key ^ 1u) : next != kNone) return false;
  std::copy(order.begin(), order.end(), slots.begin());
  return true;
}

FanOrderer::u32 FanOrderer::ccw_after_side(FanSlot s, std::span<const u32> hex_vertices) {
  const int e = s.local_edge();
  const u32* hex = hex_vertices.data() + 8 * std::size_t{s.hex().value};
  const u32 a = hex[cell::kEdgeVertices[e][0]], b = hex[cell::kEdgeVertices[e][1]];
  const bool forward = a < b;
  for (u32 side = 0; side < 2; ++side) {
    if (cell::face_runs_along(cell::kEdgeFaces[e][side], e) == forward) return side;
  }
  return 0;
}

}  // namespace hexproof::detail
