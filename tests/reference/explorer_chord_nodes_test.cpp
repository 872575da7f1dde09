#include "reference/export/explorer_chord_nodes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "reference/mesh/ids.h"

namespace hexproof {
namespace {

// A strip of three quads, bottom vertices 0..3, top 4..7, and a triangle 3, 8, 7 at its end:
//   4 - 5 - 6 - 7
//   |   |   |   | >8
//   0 - 1 - 2 - 3
const std::vector<std::uint32_t> kOffsets{0, 4, 8, 12, 15};
const std::vector<std::uint32_t> kPoints{0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 8, 7};

ChordNodeLists lists(const std::vector<std::vector<std::uint32_t>>& nodes, const std::vector<std::uint8_t>& hub) {
  ChordNodeLists out;
  for (const auto& n : nodes) {
    out.vertices.insert(out.vertices.end(), n.begin(), n.end());
    out.offsets.push_back(static_cast<std::uint32_t>(out.vertices.size()));
  }
  out.hub = hub;
  return out;
}

TEST(PolygonSides, AcrossAQuadLandsInThePolygonBeyond) {
  const PolygonSides sides(kOffsets, kPoints, 9);
  EXPECT_EQ(sides.ends(3), (std::array<std::uint32_t, 2>{4, 0}));
  EXPECT_EQ(sides.joining(5, 1), (std::vector<std::uint32_t>{1, 7}));
  EXPECT_EQ(sides.across(3), 7u);   // 1-5 seen from the second quad
  EXPECT_EQ(sides.across(7), 11u);  // 2-6 seen from the third quad
  EXPECT_EQ(sides.across(11), 14u);  // 3-7 seen from the triangle
  EXPECT_EQ(sides.across(12), kNone);  // the triangle has no side across
  EXPECT_EQ(sides.across(0), 2u);      // 5-4 is on no other polygon: the side itself
}

// The chord along the strip: its first edge as a side, the others across; then a hub and a
// chain go as lists, and an edge after them as a side again.
TEST(ChordNodes, EdgesAcrossQuadsGoAsCodesAndDecodeBack) {
  const PolygonSides sides(kOffsets, kPoints, 9);
  const ChordNodeLists nodes = lists({{4, 0}, {1, 5}, {6, 2}, {3, 7}, {3, 8, 7}, {0, 1, 2}, {1, 2}},
                                     {0, 0, 0, 0, 1, 0, 0});
  const ChordNodeCodes codes = encode_chord_nodes(sides, nodes);
  EXPECT_EQ(codes.code, (std::vector<std::uint8_t>{kNodeSide, kNodeAcross, kNodeAcross, kNodeAcross, kNodeHub,
                                                   kNodeChain, kNodeSide}));
  EXPECT_EQ(codes.sides, (std::vector<std::uint32_t>{3, 4}));
  EXPECT_EQ(codes.list_offsets, (std::vector<std::uint32_t>{0, 3, 6}));
  const ChordNodeLists back = decode_chord_nodes(sides, codes);
  ASSERT_EQ(back.offsets, nodes.offsets);
  EXPECT_EQ(back.hub, nodes.hub);
  for (std::size_t p = 0; p < nodes.hub.size(); ++p) {
    std::vector<std::uint32_t> a(nodes.vertices.begin() + nodes.offsets[p], nodes.vertices.begin() + nodes.offsets[p + 1]);
    std::vector<std::uint32_t> b(back.vertices.begin() + back.offsets[p], back.vertices.begin() + back.offsets[p + 1]);
    if (nodes.hub[p] == 0 && a.size() == 2) {  // an edge: its ends either way round
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
    }
    EXPECT_EQ(a, b) << "point " << p;
  }
}

// The side chosen for an edge on two quads is the one whose quad leads to the next point.
TEST(ChordNodes, ASideIsChosenSoThatTheNextPointGoesAcross) {
  const PolygonSides sides(kOffsets, kPoints, 9);
  const ChordNodeCodes codes = encode_chord_nodes(sides, lists({{2, 6}, {1, 5}, {0, 4}}, {0, 0, 0}));
  EXPECT_EQ(codes.code, (std::vector<std::uint8_t>{kNodeSide, kNodeAcross, kNodeAcross}));
  EXPECT_EQ(codes.sides, (std::vector<std::uint32_t>{5}));  // 2-6 as the second quad's side, not the third's
}

// Points that name their nodes code as the lists of those nodes written out point by point:
// the strip's edges walked there and back (each node named twice), with a hub between.
TEST(ChordNodes, PointsNamingNodesCodeAsTheirNodesWrittenOut) {
  const PolygonSides sides(kOffsets, kPoints, 9);
  const std::vector<std::vector<std::uint32_t>> node_vertices = {{4, 0}, {1, 5}, {6, 2}, {3, 8, 7}};
  const ChordNodeLists nodes = lists(node_vertices, {0, 0, 0, 1});
  const std::vector<std::uint32_t> point_nodes = {0, 1, 2, 3, 2, 1, 0};
  std::vector<std::vector<std::uint32_t>> written;
  std::vector<std::uint8_t> hub;
  for (std::uint32_t k : point_nodes) written.push_back(node_vertices[k]), hub.push_back(nodes.hub[k]);
  const ChordNodeCodes want = encode_chord_nodes(sides, lists(written, hub));
  const ChordNodeCodes got = encode_chord_nodes(sides, nodes, point_nodes);
  EXPECT_EQ(got.code, want.code);
  EXPECT_EQ(got.code, (std::vector<std::uint8_t>{kNodeSide, kNodeAcross, kNodeAcross, kNodeHub, kNodeSide, kNodeAcross,
                                                 kNodeAcross}));
  EXPECT_EQ(got.sides, want.sides);
  EXPECT_EQ(got.list_offsets, want.list_offsets);
  EXPECT_EQ(got.list_vertices, want.list_vertices);
  const std::vector<std::uint32_t> past_the_end = {0, 4};
  EXPECT_THROW(encode_chord_nodes(sides, nodes, past_the_end), std::out_of_range);
}

TEST(ChordNodes, AcrossFromNothingIsRefused) {
  const PolygonSides sides(kOffsets, kPoints, 9);
  ChordNodeCodes codes;
  codes.code = {kNodeAcross};
  EXPECT_THROW(decode_chord_nodes(sides, codes), std::out_of_range);
}

}  // namespace
}  // namespace hexproof
