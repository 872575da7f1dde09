// The star of one vertex, seen through its link: the triangulated surface with one triangle per
// hex corner at the vertex, whose vertices are the mesh edges at the vertex and whose edges are
// the mesh faces at the vertex. Several validator families read it (vertex links, face doublets,
// pinched boundary vertices, Mitchell's condition 4), so it is gathered by one helper.
//
// Only meant for the inner loop of the validators: one VertexStar is reused for every vertex so
// that no per-vertex allocation happens once its buffers have grown.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof::validators {

// For each local corner c of the reference cell: the local edges to its three neighbours (in
// cell::kCornerNeighbours order) and the local face through c and neighbours k, k+1 (mod 3).
struct CornerTables {
  std::array<std::array<std::uint8_t, 3>, 8> edges{};
  std::array<std::array<std::uint8_t, 3>, 8> faces{};
};
const CornerTables& corner_tables();

// One link edge: a mesh face at v, the two mesh edges of it that contain v (a < b), and how many
// hex corners at v use it (1 on the boundary, 2 inside, more on an overused face).
struct LinkEdge {
  std::uint32_t face;
  std::uint32_t a, b;
  std::uint32_t uses;
};

class VertexStar {
 public:
  // Gathers the star of v. Returns false when some hex at v uses v at two corners (a hex with a
  // repeated vertex): the star is then not a cone over a surface and vertex-local checks skip v
  // (the hex is reported by hex_repeated_vertex). Also false for an unreferenced vertex.
  // Requires v < mesh.vertex_count() and `topo` built from `mesh` (not checked: it runs once
  // per vertex inside the validators, which loop over the topology's own vertices).
  bool gather(const HexMesh& mesh, const Topology& topo, VertexId v);

  // Link triangles, one per hex corner at v, in increasing hex order: hex and its three link
  // edges (faces) as indices into link_edges().
  struct Triangle {
    std::uint32_t hex;
    std::array<std::uint32_t, 3> edges;
  };
  std::span<const Triangle> triangles() const { return triangles_; }
  // Distinct faces at v, in increasing face id order.
  std::span<const LinkEdge> link_edges() const { return link_edges_; }
  // Distinct edges at v (the link vertices), in increasing edge id order.
  std::span<const std::uint32_t> link_vertices() const { return link_vertices_; }
  // Index of an edge id in link_vertices(); the edge must be one of them (binary search).
  std::uint32_t link_vertex_index(std::uint32_t edge) const;

 private:
  struct Entry {
    std::uint32_t face, a, b, triangle;
    bool operator<(const Entry& o) const { return face < o.face || (face == o.face && triangle < o.triangle); }
  };
  std::vector<Triangle> triangles_;
  std::vector<Entry> entries_;
  std::vector<LinkEdge> link_edges_;
  std::vector<std::uint32_t> link_vertices_;
  std::vector<std::uint8_t> fill_;
};

// A tiny union-find over 0..n-1 for the small graphs of one vertex star.
// Inline: the vertex-link tests call it a few times per hex corner.
class SmallUnionFind {
 public:
  void reset(std::size_t n) {
    parent_.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
    components_ = n;
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent_[a] = b;
    --components_;
  }
  std::size_t components() const { return components_; }

 private:
  std::vector<std::uint32_t> parent_;
  std::size_t components_ = 0;
};

// Is the link of the gathered vertex a sphere (no boundary) or a disk (with boundary)? The
// other two arguments are scratch.
bool link_is_sphere_or_disk(const VertexStar& star, const Topology& topo, SmallUnionFind& uf,
                            std::vector<std::uint32_t>& first_triangle_of_edge);

// Components of the boundary part of a star: link edges that are boundary faces, glued at the
// link vertices they share. `max_degree`/`min_degree` are over link vertices that lie on at
// least one boundary link edge (their count of boundary faces). All zero when v has no boundary
// face. A boundary star that is one disk has exactly one component and every degree equal to 2.
struct BoundaryStarShape {
  std::size_t boundary_faces = 0;
  std::size_t components = 0;
  std::uint32_t min_degree = 0, max_degree = 0;
  bool one_cycle() const { return boundary_faces > 0 && components == 1 && min_degree == 2 && max_degree == 2; }
};
BoundaryStarShape boundary_star_shape(const VertexStar& star, const Topology& topo, SmallUnionFind& scratch,
                                      std::vector<std::uint32_t>& degree_scratch);

}  // namespace hexproof::validators
