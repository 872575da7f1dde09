#include "reference/export/explorer_chord_nodes.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "reference/export/explorer_data.h"
#include "reference/mesh/ids.h"

namespace hexproof {

PolygonSides::PolygonSides(std::span<const std::uint32_t> face_offsets, std::span<const std::uint32_t> face_points,
                           std::size_t vertex_count)
    : points_(face_points), next_(face_points.size()), low_offsets_(vertex_count + 1, 0) {
  for (std::size_t f = 0; f + 1 < face_offsets.size(); ++f) {
    const std::uint32_t first = face_offsets[f], last = face_offsets[f + 1];
    for (std::uint32_t i = first; i < last; ++i) next_[i] = i + 1 < last ? i + 1 : first;
  }
  const auto low = [&](std::uint32_t s) { return std::min(points_[s], points_[next_[s]]); };
  for (std::uint32_t s = 0; s < points_.size(); ++s) ++low_offsets_[low(s) + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) low_offsets_[v + 1] += low_offsets_[v];
  low_sides_.resize(points_.size());
  std::vector<std::uint32_t> fill(low_offsets_.begin(), low_offsets_.end() - 1);
  for (std::uint32_t s = 0; s < points_.size(); ++s) low_sides_[fill[low(s)]++] = s;
}

std::vector<std::uint32_t> PolygonSides::joining(std::uint32_t a, std::uint32_t b) const {
  std::vector<std::uint32_t> out;
  joining(a, b, out);
  return out;
}

void PolygonSides::joining(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t>& out) const {
  out.clear();
  const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
  if (lo + 1 >= low_offsets_.size()) return;
  for (std::uint32_t i = low_offsets_[lo]; i < low_offsets_[lo + 1]; ++i) {
    const auto e = ends(low_sides_[i]);
    if (std::max(e[0], e[1]) == hi) out.push_back(low_sides_[i]);
  }
}

std::uint32_t PolygonSides::across(std::uint32_t side) const {
  // A quad: four steps round its polygon come back to the side, two do not.
  const std::uint32_t opposite = next_[next_[side]];
  if (opposite == side || next_[next_[opposite]] != side) return kNone;
  const auto e = ends(opposite);
  const std::uint32_t lo = std::min(e[0], e[1]), hi = std::max(e[0], e[1]);
  std::uint32_t other = kNone, others = 0;
  for (std::uint32_t i = low_offsets_[lo]; i < low_offsets_[lo + 1]; ++i) {
    const std::uint32_t s = low_sides_[i];
    const auto se = ends(s);
    if (s != opposite && std::max(se[0], se[1]) == hi) other = s, ++others;
  }
  return others == 1 ? other : opposite;
}

namespace {

// Node k when it is one edge: its two vertices, else kNone twice.
std::array<std::uint32_t, 2> edge_of(const ChordNodeLists& nodes, std::size_t k) {
  const std::uint32_t first = nodes.offsets[k];
  if (nodes.hub[k] != 0 || nodes.offsets[k + 1] - first != 2 || nodes.vertices[first] == nodes.vertices[first + 1])
    return {kNone, kNone};
  return {nodes.vertices[first], nodes.vertices[first + 1]};
}

bool joins(const PolygonSides& sides, std::uint32_t side, std::array<std::uint32_t, 2> want) {
  if (side == kNone || want[0] == kNone) return false;
  const auto e = sides.ends(side);
  return (e[0] == want[0] && e[1] == want[1]) || (e[0] == want[1] && e[1] == want[0]);
}

// The encoder over points 0..n-1 whose node is node_of(p).
template <class NodeOf>
ChordNodeCodes encode_points(const PolygonSides& sides, const ChordNodeLists& nodes, std::size_t n, NodeOf node_of) {
  ChordNodeCodes out;
  out.code.reserve(n);
  std::vector<std::uint32_t> candidates;  // reused for every point
  std::uint32_t at = kNone;  // the previous point's side
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t node = node_of(p);
    const auto edge = edge_of(nodes, node);
    const std::uint32_t ahead = at == kNone ? kNone : sides.across(at);
    if (joins(sides, ahead, edge)) {
      out.code.push_back(kNodeAcross);
      at = ahead;
      continue;
    }
    candidates.clear();
    if (edge[0] != kNone) sides.joining(edge[0], edge[1], candidates);
    if (!candidates.empty()) {
      // The side whose quad leads on to the next point, so that it goes as kNodeAcross.
      const auto next = p + 1 < n ? edge_of(nodes, node_of(p + 1)) : std::array<std::uint32_t, 2>{kNone, kNone};
      at = candidates[0];
      for (std::uint32_t c : candidates)
        if (joins(sides, sides.across(c), next)) {
          at = c;
          break;
        }
      out.code.push_back(kNodeSide);
      out.sides.push_back(at);
      continue;
    }
    at = kNone;
    out.code.push_back(nodes.hub[node] != 0 ? kNodeHub : kNodeChain);
    out.list_vertices.insert(out.list_vertices.end(), nodes.vertices.begin() + nodes.offsets[node],
                             nodes.vertices.begin() + nodes.offsets[node + 1]);
    out.list_offsets.push_back(static_cast<std::uint32_t>(out.list_vertices.size()));
  }
  return out;
}

}  // namespace

ChordNodeCodes encode_chord_nodes(const PolygonSides& sides, const ChordNodeLists& nodes) {
  return encode_points(sides, nodes, nodes.hub.size(), [](std::size_t p) { return static_cast<std::uint32_t>(p); });
}

ChordNodeCodes encode_chord_nodes(const PolygonSides& sides, const ChordNodeLists& nodes,
                                  std::span<const std::uint32_t> point_nodes) {
  for (std::uint32_t k : point_nodes)
    if (k >= nodes.hub.size()) throw std::out_of_range("explorer chord nodes: a point names no node");
  return encode_points(sides, nodes, point_nodes.size(), [&](std::size_t p) { return point_nodes[p]; });
}

ChordNodeLists decode_chord_nodes(const PolygonSides& sides, const ChordNodeCodes& codes) {
  ChordNodeLists out;
  std::uint32_t at = kNone;
  std::size_t side = 0, list = 0;
  for (std::uint8_t code : codes.code) {
    if (code == kNodeAcross || code == kNodeSide) {
      if (code == kNodeAcross && at == kNone) throw std::out_of_range("explorer chord nodes: across from no side");
      at = code == kNodeSide ? codes.sides.at(side++) : sides.across(at);
      if (at >= sides.side_count()) throw std::out_of_range("explorer chord nodes: side past the end");
      const auto e = sides.ends(at);
      out.vertices.insert(out.vertices.end(), {e[0], e[1]});
      out.hub.push_back(0);
    } else {
      at = kNone;
      const std::uint32_t first = codes.list_offsets.at(list), last = codes.list_offsets.at(list + 1);
      out.vertices.insert(out.vertices.end(), codes.list_vertices.begin() + first, codes.list_vertices.begin() + last);
      out.hub.push_back(code == kNodeHub ? 1 : 0);
      ++list;
    }
    out.offsets.push_back(static_cast<std::uint32_t>(out.vertices.size()));
  }
  return out;
}

ChordNodeLists explorer_chord_nodes(const ExplorerData& data) {
  const auto ints = [&](const char* name) {
    const std::vector<double> v = explorer_array(data, name);
    return std::vector<std::uint32_t>(v.begin(), v.end());
  };
  const std::vector<std::uint32_t> face_offsets = ints("dual_face_offsets"), face_points = ints("dual_face_points");
  const PolygonSides sides(face_offsets, face_points, ints("dual_vertex_link").size());
  ChordNodeCodes codes;
  for (std::uint32_t c : ints("chord_point_code")) codes.code.push_back(static_cast<std::uint8_t>(c));
  codes.sides = ints("chord_point_sides");
  codes.list_offsets = ints("chord_point_offsets");
  codes.list_vertices = ints("chord_point_vertices");
  return decode_chord_nodes(sides, codes);
}

}  // namespace hexproof
