#include "reference/topology/analysable.h"

#include <algorithm>
#include <string>

#include "reference/mesh/errors.h"
#include "reference/mesh/seams.h"

namespace hexproof {

void require_analysable(const HexMesh& mesh, const Topology& topo) {
  for (HexId h : mesh.hexes()) {
    auto v = mesh.hex(h);
    std::array<std::uint32_t, 8> s;
    std::copy(v.begin(), v.end(), s.begin());
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end()) {
      throw InvalidMeshError("hex " + std::to_string(h.value) + " has a repeated vertex (" +
                             std::to_string(*std::adjacent_find(s.begin(), s.end())) +
                             "); run `hexproof validate` for details");
    }
  }
  if (!topo.overused_faces().empty()) {
    const auto f = topo.overused_faces()[0];
    throw InvalidMeshError("face " + std::to_string(f.value) + " is shared by " +
                           std::to_string(topo.face_use_count(f)) + " hexes; run `hexproof validate` for details");
  }
  if (!topo.non_manifold_edges().empty()) {
    // Usually an unstitched seam: say so in words that lead to --unglue.
    const SeamReport seams = find_seams(mesh);
    if (!seams.edges.empty()) throw InvalidMeshError("unstitched seam: " + describe_seams(seams));
    const auto e = topo.non_manifold_edges()[0];
    const auto ends = topo.edge_vertices(e);
    throw InvalidMeshError("the hexes around edge " + std::to_string(ends[0].value) + "-" +
                           std::to_string(ends[1].value) +
                           " do not form a single fan; run `hexproof validate` for details");
  }
}

}  // namespace hexproof
