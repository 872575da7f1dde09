#include "properties/complex_properties.h"

#include <vector>

#include "reference/common/union_find.h"

using namespace hexproof::detail;

namespace hexproof::properties {
namespace {
std::string str(std::size_t x) { return std::to_string(x); }
}  // namespace

std::string euler_volume_is_half_boundary(const Topology& topo) {
  std::int64_t used = 0, boundary_vertices = 0, boundary_edges = 0;
  for (std::uint32_t v = 0; v < topo.vertex_count(); ++v) {
    used += !topo.vertex_hexes(VertexId(v)).empty();
    boundary_vertices += topo.vertex_on_boundary(VertexId(v));
  }
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) boundary_edges += topo.edge_on_boundary(EdgeId(e));
  const auto volume = used - static_cast<std::int64_t>(topo.edge_count()) +
                      static_cast<std::int64_t>(topo.face_count()) - static_cast<std::int64_t>(topo.hex_count());
  const auto boundary = boundary_vertices - boundary_edges + static_cast<std::int64_t>(topo.boundary_face_count());
  if (2 * volume != boundary)
    return "V - E + F - H = " + std::to_string(volume) + " but the boundary's Euler characteristic is " +
           std::to_string(boundary);
  // Per boundary component: group boundary faces through boundary edges.
  std::vector<std::uint32_t> bface_index(topo.face_count(), 0xFFFFFFFFu);
  std::vector<std::uint32_t> bfaces;
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    if (topo.face_on_boundary(FaceId(f))) {
      bface_index[f] = static_cast<std::uint32_t>(bfaces.size());
      bfaces.push_back(f);
    }
  }
  UnionFind uf(bfaces.size());
  std::vector<std::uint32_t> first_face_of_edge(topo.edge_count(), 0xFFFFFFFFu);
  for (std::uint32_t i = 0; i < bfaces.size(); ++i) {
    for (EdgeId e : topo.face_edges(FaceId(bfaces[i]))) {
      if (first_face_of_edge[e.value] == 0xFFFFFFFFu) {
        first_face_of_edge[e.value] = i;
      } else {
        uf.unite(first_face_of_edge[e.value], i);
      }
    }
  }
  std::vector<std::int64_t> chi(bfaces.size(), 0);
  for (std::uint32_t i = 0; i < bfaces.size(); ++i) ++chi[uf.find(i)];
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    if (topo.edge_on_boundary(EdgeId(e))) --chi[uf.find(first_face_of_edge[e])];
  }
  std::vector<std::uint8_t> seen(topo.vertex_count(), 0);
  for (std::uint32_t i = 0; i < bfaces.size(); ++i) {
    for (VertexId v : topo.face_vertices(FaceId(bfaces[i]))) {
      if (!seen[v.value]) {
        seen[v.value] = 1;
        ++chi[uf.find(i)];
      }
    }
  }
  for (std::uint32_t i = 0; i < bfaces.size(); ++i) {
    if (uf.find(i) == i && chi[i] % 2 != 0)
      return "a boundary component (face " + str(bfaces[i]) + ") has odd Euler characteristic " +
             std::to_string(chi[i]);
  }
  return {};
}

std::string links_are_chains_between_corners(const Topology& topo, const BaseComplex& bc) {
  std::size_t edges = 0;
  for (std::uint32_t l = 0; l < bc.link_count(); ++l) {
    const auto le = bc.link_edges(l);
    if (le.empty()) return "link " + str(l) + " is empty";
    edges += le.size();
    for (EdgeId e : le) {
      if (bc.link_of_edge(e) != l)
        return "edge " + str(e.value) + " listed in link " + str(l) + " but mapped elsewhere";
    }
    // Walk the chain from `front`.
    VertexId at = bc.link(l).front;
    for (std::size_t i = 0; i < le.size(); ++i) {
      const auto ends = topo.edge_vertices(le[i]);
      if (ends[0] != at && ends[1] != at) return "link " + str(l) + " is not a chain at edge " + str(le[i].value);
      if (i > 0 && bc.vertex_is_corner(at)) return "link " + str(l) + " passes through corner " + str(at.value);
      at = ends[0] == at ? ends[1] : ends[0];
    }
    if (at != bc.link(l).back) return "link " + str(l) + " does not end at its back vertex";
    if (bc.link(l).closed) {
      if (bc.link(l).front != bc.link(l).back) return "closed link " + str(l) + " does not close";
    } else if (!bc.vertex_is_corner(bc.link(l).front) || !bc.vertex_is_corner(bc.link(l).back)) {
      return "open link " + str(l) + " does not end at corners";
    }
  }
  if (edges != bc.complex_edge_count())
    return "links hold " + str(edges) + " edges, the complex " + str(bc.complex_edge_count());
  std::size_t flagged = 0;
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) flagged += bc.edge_in_complex(EdgeId(e));
  if (flagged != edges) return str(flagged) + " edges are flagged complex, links hold " + str(edges);
  return {};
}

std::string singularities_lie_on_the_complex(const Topology& topo, const SingularityGraph& sing,
                                             const BaseComplex& bc) {
  for (EdgeId e : sing.irregular_edges()) {
    if (!bc.edge_in_complex(e)) return "irregular edge " + str(e.value) + " is not a complex edge";
  }
  for (VertexId v : sing.singular_vertices()) {
    if (!bc.vertex_is_corner(v)) return "singular vertex " + str(v.value) + " is not a corner";
  }
  for (VertexId v : bc.corners()) {
    if (!bc.vertex_is_corner(v) || v.value >= topo.vertex_count()) return "corner list and flags disagree";
  }
  return {};
}

std::string components_are_face_connected_cells(const Topology& topo, const BaseComplex& bc) {
  UnionFind uf(topo.hex_count());
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    const auto hf = topo.face_halffaces(FaceId(f));
    if (hf.size() != 2 || bc.face_in_complex(FaceId(f))) continue;
    if (bc.component_of_hex(hf[0].hex()) != bc.component_of_hex(hf[1].hex()))
      return "face " + str(f) + " is outside the complex but separates two components";
    uf.unite(hf[0].hex().value, hf[1].hex().value);
  }
  for (std::uint32_t c = 0; c < bc.component_count(); ++c) {
    const auto hexes = bc.component_hexes(c);
    for (HexId h : hexes) {
      if (uf.find(h.value) != uf.find(hexes[0].value))
        return "component " + str(c) + " is not face-connected inside (hex " + str(h.value) + ")";
    }
  }
  return {};
}

}  // namespace hexproof::properties
