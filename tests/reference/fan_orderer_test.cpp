#include "reference/topology/fan_orderer.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <vector>

#include "generators/grid.h"
#include "support/test_meshes.h"
#include "validators/damaged_grid.h"

namespace hexproof {
namespace {

// What one orderer path made of one edge's slots.
struct Ordered {
  bool ok = false, closed = false, free_face = false;
  std::vector<FanSlot> slots;
  bool operator==(const Ordered& o) const {
    return ok == o.ok && closed == o.closed && free_face == o.free_face &&
           std::equal(slots.begin(), slots.end(), o.slots.begin(), o.slots.end(),
                      [](FanSlot a, FanSlot b) { return a.packed == b.packed; });
  }
};

// Both paths (pair by pair below kSmallFan, by sorting always) on every edge of m, from the slots
// as Topology::build hands them over (half-edges in increasing order, side bits clear); returns
// the largest fan seen, so that each test can say it reached the sorted path too.
std::size_t expect_same_orders(const HexMesh& m) {
  const Topology t = Topology::build(m);
  detail::FanOrderer orderer;
  std::size_t largest = 0, disagreements = 0;
  for (EdgeId e : t.edges()) {
    std::vector<FanSlot> input;
    for (FanSlot s : t.edge_fan(e)) input.push_back(FanSlot{s.packed & ~1u});
    std::sort(input.begin(), input.end(), [](FanSlot a, FanSlot b) { return a.packed < b.packed; });
    largest = std::max(largest, input.size());
    Ordered fast, sorted;
    fast.slots = sorted.slots = input;
    fast.ok = orderer.order(fast.slots, t.hex_faces(), m.hex_vertices, fast.closed, fast.free_face);
    sorted.ok = orderer.order_by_sorting(sorted.slots, t.hex_faces(), m.hex_vertices, sorted.closed, sorted.free_face);
    disagreements += !(fast == sorted);
    // Topology::build's own fan is the same order.
    if (fast.ok) {
      disagreements += !std::equal(fast.slots.begin(), fast.slots.end(), t.edge_fan(e).begin(), t.edge_fan(e).end(),
                                   [](FanSlot a, FanSlot b) { return a.packed == b.packed; });
    }
  }
  EXPECT_EQ(disagreements, 0u);
  return largest;
}

TEST(FanOrderer, SmallFansAgreeWithSortingOnHandBuiltMeshes) {
  for (const HexMesh& m : {generators::make_grid(3, 3, 2), testing::single_hex(), testing::doublet(),
                           testing::cubes_sharing_edge(), testing::cubes_sharing_vertex(),
                           testing::three_hexes_on_one_face(), testing::star_from_link(testing::torus_link())}) {
    expect_same_orders(m);
  }
}

// Rings around one edge: fans on both sides of kSmallFan.
TEST(FanOrderer, RingsOnBothSidesOfTheSmallFanLimit) {
  std::size_t largest = 0;
  for (int n = 3; n <= 2 * static_cast<int>(detail::FanOrderer::kSmallFan) + 2; ++n) {
    largest = std::max(largest, expect_same_orders(testing::star_from_link([&] {
      // A bipyramid link of ring n: its two poles are mesh edges in n hexes each.
      std::vector<testing::LinkTriangle> link;
      const auto ring = static_cast<std::uint32_t>(n);
      for (std::uint32_t i = 0; i < ring; ++i) {
        link.push_back({{ring, i, (i + 1) % ring}});
        link.push_back({{ring + 1, (i + 1) % ring, i}});
      }
      return link;
    }())));
  }
  EXPECT_GT(largest, detail::FanOrderer::kSmallFan);
}

RC_GTEST_PROP(FanOrderer, SmallFansAgreeWithSortingOnDamagedGrids, ()) {
  const HexMesh m = testing::damaged_grid(*rc::gen::arbitrary<bool>());
  expect_same_orders(m);
}

}  // namespace
}  // namespace hexproof
