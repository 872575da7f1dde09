// A polygon surface with its derived connectivity: the shape of a dual surface (one polygon,
// almost always a quad, per visit of a sheet to a base-complex component). Edges are numbered
// by their sorted vertex pair; an edge may carry one face (boundary), two (interior) or more
// (non-manifold), and every such case is kept.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/ids.h"

namespace hexproof {

class PolygonSurface {
 public:
  // Accessors take vertex, face and edge ids below vertex_count(), face_count() and
  // edge_count(); none is range-checked. The object owns all its data and may be moved.
  // `points` holds 3 coordinates per vertex; `faces` lists each face's vertices in cyclic order.
  // `side_keys` (empty, or aligned with `faces`) tells apart distinct edges joining the same two
  // vertices: sides are one edge when both their vertices and their keys agree.
  static PolygonSurface build(std::vector<double> points, detail::Csr<std::uint32_t> faces,
                              const std::vector<std::uint32_t>& side_keys = {});

  std::size_t vertex_count() const { return points_.size() / 3; }
  std::size_t face_count() const { return faces_.size(); }
  std::size_t edge_count() const { return edges_.size(); }
  IdRange<SurfaceVertexId> vertices() const { return id_range<SurfaceVertexId>(vertex_count()); }
  IdRange<SurfaceEdgeId> edges() const { return id_range<SurfaceEdgeId>(edge_count()); }
  std::span<const double> points() const { return points_; }
  std::span<const std::uint32_t> face_vertices(std::uint32_t f) const { return faces_[f]; }
  const detail::Csr<std::uint32_t>& faces() const { return faces_; }
  // Side k of face f joins its corners k and k+1.
  std::span<const std::uint32_t> face_edges(std::uint32_t f) const { return face_edges_[f]; }
  std::array<SurfaceVertexId, 2> edge_vertices(SurfaceEdgeId e) const { return edges_[e.value]; }
  // Faces using the edge (a face using it twice appears twice), increasing.
  std::span<const std::uint32_t> edge_faces(SurfaceEdgeId e) const { return edge_faces_[e.value]; }
  std::span<const std::uint32_t> vertex_faces(SurfaceVertexId v) const { return vertex_faces_[v.value]; }
  std::span<const std::uint32_t> vertex_edges(SurfaceVertexId v) const { return vertex_edges_[v.value]; }
  bool edge_on_boundary(SurfaceEdgeId e) const { return edge_faces(e).size() == 1; }
  bool edge_non_manifold(SurfaceEdgeId e) const { return edge_faces(e).size() > 2; }

  // --- whole-surface measures --------------------------------------------------------------
  std::size_t boundary_edge_count() const { return boundary_edges_; }
  std::size_t non_manifold_edge_count() const { return non_manifold_edges_; }
  std::int64_t euler_characteristic() const {
    return static_cast<std::int64_t>(vertex_count()) - static_cast<std::int64_t>(edge_count()) +
           static_cast<std::int64_t>(face_count());
  }
  // Connected pieces (through shared edges) and loops of boundary edges (connected pieces of
  // the boundary-edge graph).
  std::size_t piece_count() const { return pieces_; }
  std::size_t boundary_loop_count() const { return boundary_loops_; }
  // Faces can be oriented so that every interior manifold edge is walked both ways.
  bool orientable() const { return orientable_; }

 private:
  // The steps of build, in order.
  void number_edges(const std::vector<std::uint32_t>& side_keys);
  void count_pieces_and_loops();
  void orient();

  std::vector<double> points_;
  detail::Csr<std::uint32_t> faces_, face_edges_, edge_faces_, vertex_faces_, vertex_edges_;
  std::vector<std::array<SurfaceVertexId, 2>> edges_;
  std::size_t boundary_edges_ = 0, non_manifold_edges_ = 0, pieces_ = 0, boundary_loops_ = 0;
  bool orientable_ = true;
};

}  // namespace hexproof
