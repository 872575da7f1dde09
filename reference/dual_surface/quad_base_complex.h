// The 2D base complex of a dual surface ([Xu18] §3.1): the quad-mesh analogue of the
// 3D base complex, on which chords are defined.
//
// Definitions (docs/definitions.md, "Dual surfaces"):
// - singular vertices: interior vertices with valence (faces around) other than 4, boundary
//   vertices with valence other than 2, vertices of non-quad faces and vertices on a
//   non-manifold edge or with a non-manifold edge star;
// - separatrices: from every singular vertex, along each interior edge, straight on across
//   regular interior vertices (to the edge sharing no face with the incoming one), stopping at
//   singular vertices and at the boundary;
// - complex edges: separatrix, boundary and non-manifold edges and the sides of non-quad faces;
// - corners: singular vertices, vertices with a number of complex edges other than 0 or 2, and
//   vertices where two complex edges meet at a turn (they share a face);
// - links: chains of complex edges between corners; 2D components: faces joined across
//   non-complex edges; directions: (quad, axis) slots joined across those edges.
// Every id is numbered by its smallest member.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/cell_complex_view.h"
#include "reference/common/csr.h"
#include "reference/common/edge_chains.h"
#include "reference/dual_surface/polygon_surface.h"
#include "reference/mesh/ids.h"

namespace hexproof {

class QuadBaseComplex {
 public:
  static QuadBaseComplex build(const PolygonSurface& surface);

  // Ids: surface vertices and edges are those of the PolygonSurface it was built from; 2D
  // components and links are its own. Every accessor takes an id smaller than its count
  // (unchecked: the ids come from this object or from that surface).
  std::size_t singular_vertex_count() const { return singular_count_; }
  std::size_t corner_count() const { return corner_count_; }
  std::size_t link_count() const { return chains_.chains.size(); }
  std::size_t component_count() const { return component_faces_.size(); }
  IdRange<QuadLinkId> links() const { return id_range<QuadLinkId>(link_count()); }
  IdRange<QuadComponentId> components() const { return id_range<QuadComponentId>(component_count()); }
  bool vertex_singular(SurfaceVertexId v) const { return singular_[v.value] != 0; }
  bool vertex_is_corner(SurfaceVertexId v) const { return corner_[v.value] != 0; }
  bool edge_in_complex(SurfaceEdgeId e) const { return chains_.chain_of_edge[e.value] != kNone; }

  // The component holding surface face f.
  QuadComponentId component_of_face(std::uint32_t f) const { return QuadComponentId(component_of_face_[f]); }
  // Surface faces of component c, increasing.
  std::span<const std::uint32_t> component_faces(QuadComponentId c) const { return component_faces_[c.value]; }
  // Directions of component c: 2 for a component of quads, 0 for one non-quad face.
  std::uint32_t component_directions(QuadComponentId c) const { return directions_[c.value]; }
  // Links bounding component c (increasing), and those running along its direction d (0..2).
  IdSpan<QuadLinkId> component_links(QuadComponentId c) const { return IdSpan<QuadLinkId>(component_links_[c.value]); }
  IdSpan<QuadLinkId> component_direction_links(QuadComponentId c, std::uint32_t d) const {
    return IdSpan<QuadLinkId>(direction_links_[3 * c.value + d]);
  }
  // Surface edges and vertices of link l in walking order (vertices: one more than edges on an
  // open link, as many on a closed one).
  std::span<const SurfaceEdgeId> link_edges(QuadLinkId l) const { return chains_.edges[l.value]; }
  std::span<const SurfaceVertexId> link_vertices(QuadLinkId l) const { return chains_.vertices[l.value]; }
  bool link_closed(QuadLinkId l) const { return chains_.chains[l.value].closed; }
  // The components on the two sides of a link, smaller first; the second holds
  // CellComplexView::kOutside (not a valid component, not kNone) when the link has one side.
  std::array<QuadComponentId, 2> link_components(QuadLinkId l) const {
    const auto& sides = link_sides_[l.value];
    return {QuadComponentId(sides[0]), QuadComponentId(sides[1])};
  }
  // Links on a non-manifold edge: only two of their sides are recorded in link_components.
  std::size_t non_manifold_link_count() const { return non_manifold_links_; }

  // Components as cells, links as both elements and sides (valid while this object lives).
  detail::CellComplexView cell_view() const;

 private:
  // The steps of build, in order.
  void mark_singular_vertices(const PolygonSurface& s);
  std::vector<std::uint8_t> complex_edges(const PolygonSurface& s) const;
  void mark_corners(const PolygonSurface& s, const std::vector<std::uint8_t>& in_complex);
  std::vector<std::uint32_t> components_and_directions(const PolygonSurface& s,
                                                       const std::vector<std::uint8_t>& in_complex);
  void component_link_rows(const PolygonSurface& s, const std::vector<std::uint32_t>& direction_of_slot);
  void link_sides(const PolygonSurface& s);

  std::vector<std::uint8_t> singular_, corner_;
  std::size_t singular_count_ = 0, corner_count_ = 0, non_manifold_links_ = 0;
  detail::EdgeChainsOf<SurfaceVertexId, SurfaceEdgeId> chains_;
  std::vector<std::uint32_t> component_of_face_, directions_;
  detail::Csr<std::uint32_t> component_faces_, component_links_, direction_links_;
  std::vector<std::array<std::uint32_t, 2>> link_sides_;
};

}  // namespace hexproof
