// Orders the hexes around one mesh edge into a fan (Topology::build's last step): one ordering
// per edge, with scratch arrays reused from edge to edge (one FanOrderer per worker thread).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof::detail {

// Orders one edge's slots into a fan. Returns false (and leaves the order alone) when the hexes
// around the edge do not form a single chain or cycle.
class FanOrderer {
 public:
  bool order(std::span<FanSlot> slots, std::span<const std::uint32_t> hex_faces,
             std::span<const std::uint32_t> hex_vertices, bool& closed, bool& has_free_face);

 private:
  using u32 = std::uint32_t;
  struct Link {
    u32 face, slot, side;
    auto operator<=>(const Link&) const = default;
  };

  // The side (0/1 of kEdgeFaces) whose face runs from the smaller to the larger vertex.
  static u32 ccw_after_side(FanSlot s, std::span<const u32> hex_vertices);

  std::vector<Link> links_;
  std::vector<u32> partner_;
  std::vector<FanSlot> order_;
  std::vector<std::uint8_t> seen_;
};

}  // namespace hexproof::detail
