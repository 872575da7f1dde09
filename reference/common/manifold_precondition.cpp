#include "reference/common/manifold_precondition.h"

#include <algorithm>
#include <array>
#include <span>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "reference/mesh/errors.h"

namespace hexproof::detail {

namespace {

// Whether two of the hex's corners are one vertex: the 28 pairs compared (no sort), since the
// check runs three times over every hex of a mesh that almost always passes it.
bool has_repeated_vertex(std::span<const std::uint32_t, 8> v) {
  bool repeated = false;
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) repeated |= v[i] == v[j];
  }
  return repeated;
}

// The first hex with a repeated vertex, or kNone: blocks in parallel, the smallest id kept.
std::uint32_t first_hex_with_repeated_vertex(const Topology& topo) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, topo.hex_count(), 1 << 14), kNone,
      [&](const tbb::blocked_range<std::size_t>& r, std::uint32_t first) {
        for (std::size_t h = r.begin(); h < r.end() && h < first; ++h) {
          if (has_repeated_vertex(topo.hex_vertices(HexId(static_cast<std::uint32_t>(h))))) {
            first = static_cast<std::uint32_t>(h);
          }
        }
        return first;
      },
      [](std::uint32_t a, std::uint32_t b) { return std::min(a, b); });
}

}  // namespace

void require_manifold_topology(const Topology& topo, const char* stage) {
  const std::string prefix = std::string(stage) + " requires a manifold mesh: ";
  if (const std::uint32_t h = first_hex_with_repeated_vertex(topo); h != kNone) {
    const auto v = topo.hex_vertices(HexId(h));
    std::array<std::uint32_t, 8> s;
    std::copy(v.begin(), v.end(), s.begin());
    std::sort(s.begin(), s.end());
    const auto r = std::adjacent_find(s.begin(), s.end());
    throw InvalidMeshError(prefix + "hex " + std::to_string(h) + " has a repeated vertex (" + std::to_string(*r) + ")");
  }
  if (!topo.overused_faces().empty()) {
    const FaceId f = topo.overused_faces()[0];
    throw InvalidMeshError(prefix + "face " + std::to_string(f.value) + " is shared by " +
                           std::to_string(topo.face_use_count(f)) + " hexes");
  }
  if (!topo.non_manifold_edges().empty()) {
    const auto ends = topo.edge_vertices(topo.non_manifold_edges()[0]);
    throw InvalidMeshError(prefix + "the hexes around edge " + std::to_string(ends[0].value) + "-" +
                           std::to_string(ends[1].value) + " do not form a single fan");
  }
}

}  // namespace hexproof::detail
