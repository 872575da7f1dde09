#include "reference/topology/fan_orderer.h"

#include <algorithm>

#include "reference/mesh/reference_cell.h"

namespace hexproof::detail {

bool FanOrderer::order(std::span<FanSlot> slots, std::span<const u32> hex_faces, std::span<const u32> hex_vertices,
                       bool& closed, bool& has_free_face) {
  const std::size_t k = slots.size();
  links_.clear();
  for (std::size_t s = 0; s < k; ++s) {
    const u32 h = slots[s].hex().value;
    const int e = slots[s].local_edge();
    for (int side = 0; side < 2; ++side) {
      links_.push_back({hex_faces[6 * h + cell::kEdgeFaces[e][side]], static_cast<u32>(s), static_cast<u32>(side)});
    }
  }
  std::sort(links_.begin(), links_.end());
  partner_.assign(2 * k, kNone);
  std::size_t free_count = 0;
  u32 free_ends[2] = {kNone, kNone};
  bool ok = true;
  for (std::size_t i = 0; i < links_.size();) {
    std::size_t j = i;
    while (j < links_.size() && links_[j].face == links_[i].face) ++j;
    if (j - i == 1) {
      if (free_count < 2) free_ends[free_count] = 2 * links_[i].slot + links_[i].side;
      ++free_count;
    } else if (j - i == 2 && links_[i].slot != links_[i + 1].slot) {
      const u32 a = 2 * links_[i].slot + links_[i].side;
      const u32 b = 2 * links_[i + 1].slot + links_[i + 1].side;
      partner_[a] = b;
      partner_[b] = a;
    } else {
      ok = false;
    }
    i = j;
  }
  has_free_face = free_count > 0;
  if (!ok || (free_count != 0 && free_count != 2)) return false;

  // Start and direction: counter-clockwise about smaller->larger vertex where orientation
  // allows, so that the order is canonical.
  u32 start_side_key;  // 2*slot + side of the face we leave the start slot through
  if (free_count == 0) {
    closed = true;
    start_side_key = 2 * 0 + ccw_after_side(slots[0], hex_vertices);
  } else {
    closed = false;
    // A free face that is the `before` face of its slot starts a counter-clockwise walk.
    u32 chosen = kNone;
    for (u32 end : free_ends) {
      const u32 slot = end / 2;
      const u32 side = end % 2;
      if (side != ccw_after_side(slots[slot], hex_vertices)) {
        if (chosen == kNone || slot < chosen / 2) chosen = end;
      }
    }
    if (chosen == kNone) chosen = std::min(free_ends[0], free_ends[1]);
    start_side_key = chosen ^ 1u;
  }

  order_.clear();
  seen_.assign(k, 0);
  u32 current = start_side_key;
  u32 next = kNone;
  for (std::size_t step = 0; step < k; ++step) {
    const u32 slot = current / 2;
    if (seen_[slot]++) return false;
    order_.push_back(FanSlot{(slots[slot].packed & ~1u) | (current & 1u)});
    next = partner_[current];
    if (next == kNone) break;  // reached the other free end
    current = next ^ 1u;       // leave the neighbour through its other face
  }
  if (order_.size() != k) return false;
  // A cycle must close on the start slot's entry face; a chain must end on a free face.
  if (closed ? next != (start_side_key ^ 1u) : next != kNone) return false;
  std::copy(order_.begin(), order_.end(), slots.begin());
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
