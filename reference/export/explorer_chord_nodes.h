// The chord skeletons' nodes as the explorer page receives them (docs/explorer.md, "Data").
// Nearly every node of a fine base complex's chord skeletons is the midpoint of one
// dual-surface edge, and the next node along its polyline is usually the edge across the quad
// beyond it. So each polyline point goes as a code: "across" (the edge opposite the previous
// point's in the polygon beyond it: nothing more is sent), "side" (an edge given as a polygon
// side), or an explicit vertex list (a longer 2D link's chain, or a hub's face corners).
// The page runs the same decoder (explorer/src/data.js, chordPoints); this one is the
// reference the tests hold both to.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hexproof {

struct ExplorerData;

// The sides of polygons given as CSR (`face_offsets`, `face_points`): side i joins corner i and
// the next corner of its polygon (the explorer's dual_face_offsets / dual_face_points, every
// sheet's polygons one after another, so side numbers are corner numbers).
class PolygonSides {
 public:
  PolygonSides(std::span<const std::uint32_t> face_offsets, std::span<const std::uint32_t> face_points,
               std::size_t vertex_count);
  std::size_t side_count() const { return points_.size(); }
  std::array<std::uint32_t, 2> ends(std::uint32_t side) const { return {points_[side], points_[next_[side]]}; }
  // The sides joining a and b (either way round), increasing; the second form into `out`
  // (cleared first), so that a caller asking for many edges reuses one buffer.
  std::vector<std::uint32_t> joining(std::uint32_t a, std::uint32_t b) const;
  void joining(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t>& out) const;
  // The side across the quad from `side`, seen from the polygon beyond it: the opposite side's
  // one other side with the same two ends, or the opposite side itself when it has none or more
  // than one (a boundary or non-manifold edge). kNone when `side`'s polygon is not a quad.
  std::uint32_t across(std::uint32_t side) const;

 private:
  std::span<const std::uint32_t> points_;  // the caller's, which must outlive this
  std::vector<std::uint32_t> next_;          // per side, the next side of its polygon
  std::vector<std::uint32_t> low_offsets_, low_sides_;  // sides by their smaller end (CSR)
};

enum ChordNodeCode : std::uint8_t { kNodeAcross = 0, kNodeSide = 1, kNodeChain = 2, kNodeHub = 3 };

// Per point, in polyline order: its node's dual-surface vertices (CSR) and whether it is a hub.
struct ChordNodeLists {
  std::vector<std::uint32_t> offsets{0}, vertices;
  std::vector<std::uint8_t> hub;
};

// Per point its code; per kNodeSide point its side; per kNodeChain or kNodeHub point its list.
struct ChordNodeCodes {
  std::vector<std::uint8_t> code;
  std::vector<std::uint32_t> sides;
  std::vector<std::uint32_t> list_offsets{0}, list_vertices;
};

// A node of two distinct vertices that a polygon side joins goes as that side (or as
// kNodeAcross when the previous point's side leads to it); every other node as its list.
ChordNodeCodes encode_chord_nodes(const PolygonSides& sides, const ChordNodeLists& nodes);
// The same for points that name their nodes: point p is node `point_nodes[p]` of `nodes` (a
// node shared by two polylines is listed once and named twice).
ChordNodeCodes encode_chord_nodes(const PolygonSides& sides, const ChordNodeLists& nodes,
                                  std::span<const std::uint32_t> point_nodes);
// Back to the lists, a side's node as the side's two ends (a chain of one edge: its midpoint is
// the same either way round).
ChordNodeLists decode_chord_nodes(const PolygonSides& sides, const ChordNodeCodes& codes);
// The page's chord nodes decoded from its arrays (for tests and tools).
ChordNodeLists explorer_chord_nodes(const ExplorerData& data);

}  // namespace hexproof
