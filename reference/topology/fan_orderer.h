// Orders the hexes around one mesh edge into a fan (Topology::build's last step): one ordering
// per edge, with scratch arrays reused from edge to edge (one FanOrderer per worker thread).
#pragma once

#include <array>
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
  // The same through std::sort and vectors at any size (`order` takes this path above kSmallFan
  // slots only, and sorts in fixed arrays below): for the tests that compare both.
  bool order_by_sorting(std::span<FanSlot> slots, std::span<const std::uint32_t> hex_faces,
                        std::span<const std::uint32_t> hex_vertices, bool& closed, bool& has_free_face);

  // Fans up to this many hexes (nearly every edge of a real mesh) sort their sides by insertion
  // in fixed arrays: cheaper than std::sort, and no vector is touched.
  static constexpr std::size_t kSmallFan = 8;

 private:
  using u32 = std::uint32_t;
  using u64 = std::uint64_t;
  // How the slots' sides pair up through shared faces. A side is 2*slot + side.
  struct Pairing {
    bool ok = true;               // every face is at one side, or at two sides of different slots
    std::size_t free_count = 0;   // sides whose face no other side has
    u32 free_ends[2] = {kNone, kNone};  // the first two of those (which two first does not matter)
    void add_free(u32 side_key) {
      if (free_count < 2) free_ends[free_count] = side_key;
      ++free_count;
    }
  };

  // Each side's key, face << 32 | side, sorted (by std::sort, or by insertion in a fixed array
  // for small fans), then its runs of equal faces paired up.
  static void side_keys(FanSlot s, u32 slot, std::span<const u32> hex_faces, u64* out);
  Pairing pair_by_sorting(std::span<const FanSlot> slots, std::span<const u32> hex_faces, std::span<u32> partner);
  static Pairing pair_small(std::span<const FanSlot> slots, std::span<const u32> hex_faces, std::span<u32> partner);
  static Pairing pair_runs(std::span<const u64> sorted, std::span<u32> partner);
  // The walk from the pairing to the canonical order, into `order` (k entries).
  static bool walk(std::span<FanSlot> slots, std::span<const u32> hex_vertices, const Pairing& pairing,
                   std::span<const u32> partner, std::span<FanSlot> order, bool& closed, bool& has_free_face);

  // The side (0/1 of kEdgeFaces) whose face runs from the smaller to the larger vertex.
  static u32 ccw_after_side(FanSlot s, std::span<const u32> hex_vertices);

  std::vector<u64> keys_;
  std::vector<u32> partner_;
  std::vector<FanSlot> order_;
};

}  // namespace hexproof::detail
