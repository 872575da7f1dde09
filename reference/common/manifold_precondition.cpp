#include "reference/common/manifold_precondition.h"

#include <algorithm>
#include <array>
#include <string>

#include "reference/mesh/errors.h"

namespace hexproof::detail {

void require_manifold_topology(const Topology& topo, const char* stage) {
  const std::string prefix = std::string(stage) + " requires a manifold mesh: ";
  for (std::uint32_t h = 0; h < topo.hex_count(); ++h) {
    const auto v = topo.hex_vertices(HexId(h));
    std::array<std::uint32_t, 8> s;
    std::copy(v.begin(), v.end(), s.begin());
    std::sort(s.begin(), s.end());
    if (const auto r = std::adjacent_find(s.begin(), s.end()); r != s.end())
      throw InvalidMeshError(prefix + "hex " + std::to_string(h) + " has a repeated vertex (" + std::to_string(*r) +
                             ")");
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
