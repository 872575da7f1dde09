#include "validators/vertex_star.h"

#include <algorithm>

#include "reference/mesh/reference_cell.h"

namespace hexproof::validators {
namespace {

constexpr CornerTables make_corner_tables() {
  CornerTables t{};
  for (int c = 0; c < 8; ++c) {
    const auto& n = cell::kCornerNeighbours[c];
    for (int k = 0; k < 3; ++k) {
      for (int e = 0; e < 12; ++e) {
        const auto& ev = cell::kEdgeVertices[e];
        if ((ev[0] == c && ev[1] == n[k]) || (ev[1] == c && ev[0] == n[k]))
          t.edges[c][k] = static_cast<std::uint8_t>(e);
      }
      for (int f = 0; f < 6; ++f) {
        int found = 0;
        for (auto x : cell::kFaceVertices[f]) {
          if (x == c || x == n[k] || x == n[(k + 1) % 3]) ++found;
        }
        if (found == 3) t.faces[c][k] = static_cast<std::uint8_t>(f);
      }
    }
  }
  return t;
}
constexpr CornerTables kCornerTables = make_corner_tables();

}  // namespace

const CornerTables& corner_tables() { return kCornerTables; }

bool VertexStar::gather(const HexMesh& mesh, const Topology& topo, VertexId v) {
  triangles_.clear();
  entries_.clear();
  link_edges_.clear();
  link_vertices_.clear();
  const auto hexes = topo.vertex_hexes(v);
  if (hexes.empty()) return false;
  for (std::uint32_t h : hexes) {
    const auto hv = mesh.hex(HexId(h));
    int corner = -1;
    for (int c = 0; c < 8; ++c) {
      if (hv[c] != v.value) continue;
      if (corner >= 0) return false;  // v used twice by this hex
      corner = c;
    }
    const auto tri = static_cast<std::uint32_t>(triangles_.size());
    std::array<std::uint32_t, 3> e{};
    for (int k = 0; k < 3; ++k) e[k] = topo.hex_edge(HexId(h), kCornerTables.edges[corner][k]).value;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t f = topo.hex_face(HexId(h), kCornerTables.faces[corner][k]).value;
      const std::uint32_t a = e[k], b = e[(k + 1) % 3];
      entries_.push_back({f, std::min(a, b), std::max(a, b), tri});
      link_vertices_.push_back(e[k]);
    }
    triangles_.push_back({h, {0, 0, 0}});
  }
  std::sort(entries_.begin(), entries_.end());
  fill_.assign(triangles_.size(), 0);
  for (std::size_t i = 0; i < entries_.size();) {
    std::size_t j = i;
    while (j < entries_.size() && entries_[j].face == entries_[i].face) ++j;
    const auto index = static_cast<std::uint32_t>(link_edges_.size());
    link_edges_.push_back({entries_[i].face, entries_[i].a, entries_[i].b, static_cast<std::uint32_t>(j - i)});
    for (std::size_t k = i; k < j; ++k) {
      const std::uint32_t t = entries_[k].triangle;
      triangles_[t].edges[fill_[t]++] = index;  // three entries per triangle, so fill_ <= 3
    }
    i = j;
  }
  std::sort(link_vertices_.begin(), link_vertices_.end());
  link_vertices_.erase(std::unique(link_vertices_.begin(), link_vertices_.end()), link_vertices_.end());
  return true;
}

std::uint32_t VertexStar::link_vertex_index(std::uint32_t edge) const {
  return static_cast<std::uint32_t>(std::lower_bound(link_vertices_.begin(), link_vertices_.end(), edge) -
                                    link_vertices_.begin());
}

// Is the link of v (gathered in `star`) a sphere (no boundary) or a disk (with boundary)?
bool link_is_sphere_or_disk(const VertexStar& star, const Topology& topo, SmallUnionFind& uf,
                            std::vector<std::uint32_t>& first_triangle_of_edge) {
  const auto triangles = star.triangles();
  const auto edges = star.link_edges();
  bool has_boundary = false;
  for (const LinkEdge& le : edges) {
    if (le.uses > 2) return false;  // a link edge in three triangles: not a surface
    if (le.uses == 1) has_boundary = true;
  }
  for (std::uint32_t e : star.link_vertices()) {
    if (!topo.edge_fan_manifold(EdgeId(e))) return false;  // triangles at a link vertex: not one fan
  }
  // Connected: triangles glued along shared link edges.
  uf.reset(triangles.size());
  first_triangle_of_edge.assign(edges.size(), 0xFFFFFFFFu);
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    for (std::uint32_t le : triangles[t].edges) {
      if (first_triangle_of_edge[le] == 0xFFFFFFFFu) {
        first_triangle_of_edge[le] = t;
      } else {
        uf.unite(first_triangle_of_edge[le], t);
      }
    }
  }
  if (uf.components() != 1) return false;
  const auto chi = static_cast<std::int64_t>(star.link_vertices().size()) - static_cast<std::int64_t>(edges.size()) +
                   static_cast<std::int64_t>(triangles.size());
  return chi == (has_boundary ? 1 : 2);
}

BoundaryStarShape boundary_star_shape(const VertexStar& star, const Topology& topo, SmallUnionFind& uf,
                                      std::vector<std::uint32_t>& degree) {
  BoundaryStarShape shape;
  const auto vertices = star.link_vertices();
  degree.assign(vertices.size(), 0);
  uf.reset(vertices.size());
  for (const LinkEdge& le : star.link_edges()) {
    if (!topo.face_on_boundary(FaceId(le.face))) continue;
    ++shape.boundary_faces;
    const std::uint32_t a = star.link_vertex_index(le.a), b = star.link_vertex_index(le.b);
    ++degree[a];
    ++degree[b];
    uf.unite(a, b);
  }
  if (shape.boundary_faces == 0) return shape;
  shape.min_degree = 0xFFFFFFFFu;
  std::size_t isolated = 0;  // link vertices on no boundary link edge: not part of the graph
  for (std::uint32_t d : degree) {
    if (d == 0) {
      ++isolated;
      continue;
    }
    shape.min_degree = std::min(shape.min_degree, d);
    shape.max_degree = std::max(shape.max_degree, d);
  }
  shape.components = uf.components() - isolated;
  return shape;
}

}  // namespace hexproof::validators
