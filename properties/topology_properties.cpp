#include "properties/topology_properties.h"

#include <algorithm>
#include <vector>

namespace hexproof::properties {

std::string halffaces_round_trip(const HexMesh& mesh, const Topology& topo) {
  for (HexId h : mesh.hexes()) {
    for (int f = 0; f < 6; ++f) {
      const auto hfs = topo.face_halffaces(topo.hex_face(h, f));
      const bool found = std::any_of(hfs.begin(), hfs.end(), [&](HalfFace hf) { return hf.id == 6 * h.value + f; });
      if (!found) return "hex " + std::to_string(h.value) + " face " + std::to_string(f) + " not in its face's list";
    }
  }
  return {};
}

std::string fans_chain(const HexMesh& mesh, const Topology& topo) {
  for (HexId h : mesh.hexes()) {
    for (int e = 0; e < 12; ++e) {
      const auto fan = topo.edge_fan(topo.hex_edge(h, e));
      const bool found =
          std::any_of(fan.begin(), fan.end(), [&](FanSlot s) { return s.hex().value == h.value && s.local_edge() == e; });
      if (!found) return "hex " + std::to_string(h.value) + " edge " + std::to_string(e) + " not in its fan";
    }
  }
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    const EdgeId id(e);
    if (!topo.edge_fan_manifold(id)) continue;
    const auto fan = topo.edge_fan(id);
    for (std::size_t i = 0; i + 1 < fan.size(); ++i) {
      if (topo.fan_face_after(fan[i]) != topo.fan_face_before(fan[i + 1])) {
        return "edge " + std::to_string(e) + ": slots " + std::to_string(i) + " and " + std::to_string(i + 1) +
               " do not share a face";
      }
    }
    if (topo.edge_fan_closed(id) && topo.fan_face_after(fan.back()) != topo.fan_face_before(fan.front())) {
      return "edge " + std::to_string(e) + ": closed fan does not close";
    }
    if (!topo.edge_fan_closed(id) && (!topo.face_on_boundary(topo.fan_face_before(fan.front())) ||
                                      !topo.face_on_boundary(topo.fan_face_after(fan.back())))) {
      return "edge " + std::to_string(e) + ": open fan does not end on boundary faces";
    }
  }
  return {};
}

std::string boundary_edges_have_two_boundary_faces(const Topology& topo) {
  std::vector<std::uint32_t> count(topo.edge_count(), 0);
  for (FaceId f : topo.faces()) {
    if (!topo.face_on_boundary(f)) continue;
    for (EdgeId e : topo.face_edges(f)) ++count[e.value];
  }
  for (EdgeId e : topo.edges()) {
    if (topo.edge_on_boundary(e) != (count[e.value] > 0)) {
      return "edge " + std::to_string(e.value) + ": boundary flag disagrees with its boundary faces";
    }
    if (count[e.value] != 0 && count[e.value] != 2) {
      return "edge " + std::to_string(e.value) + " has " + std::to_string(count[e.value]) + " boundary faces";
    }
  }
  return {};
}

std::string incidence_counts_add_up(const Topology& topo) {
  std::size_t halffaces = 0, halfedges = 0;
  for (FaceId f : topo.faces()) halffaces += topo.face_use_count(f);
  for (EdgeId e : topo.edges()) halfedges += topo.edge_valence(e);
  if (halffaces != 6 * topo.hex_count()) return "half-face count " + std::to_string(halffaces) + " != 6 H";
  if (halfedges != 12 * topo.hex_count()) return "half-edge count " + std::to_string(halfedges) + " != 12 H";
  return {};
}

}  // namespace hexproof::properties
