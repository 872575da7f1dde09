// The singularity graph ([Xu18] §3.1): irregular edges, singular vertices and the
// singular curves they form.
//
// An edge is irregular when it is interior with valence != 4 or on the boundary with valence
// != 2. A vertex is singular when (a) it is the boundary end of an irregular edge whose other
// end is interior, (b) it has one or more than two irregular edges, or (c) it has exactly two
// whose valence or boundary status differ (the curve is split there; these are also listed in
// `kind_change_vertices`). Curves are maximal chains of irregular edges through non-singular
// vertices; a closed curve has no singular vertex at all.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"
#include "reference/common/sparse_id_map.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof {

struct SingularCurve {
  bool closed = false;
  bool on_boundary = false;  // its edges are boundary edges
  std::uint32_t valence = 0;
  VertexId front, back;  // end vertices; equal (and the first vertex) on a closed curve
};

class SingularityGraph {
 public:
  // Accessors take edge, vertex and curve ids below edge_count(), vertex_count() and
  // curve_count(); none is range-checked (they run in every per-element loop).
  // Requires a manifold topology: no hex with a repeated vertex, no face on three or more
  // hexes, every edge's hexes one fan. Throws InvalidMeshError naming the first offender
  // otherwise (require_manifold_topology).
  static SingularityGraph build(const Topology& topo);

  bool edge_irregular(EdgeId e) const { return curve_of_edge_.contains(e.value); }
  // The sizes of the topology it was built from.
  std::size_t edge_count() const { return curve_of_edge_.size(); }
  std::size_t vertex_count() const { return vertex_singular_.size(); }
  IdRange<EdgeId> edges() const { return id_range<EdgeId>(edge_count()); }
  IdRange<VertexId> vertices() const { return id_range<VertexId>(vertex_count()); }
  bool vertex_singular(VertexId v) const { return vertex_singular_[v.value] != 0; }
  std::span<const EdgeId> irregular_edges() const { return irregular_edges_; }
  std::span<const VertexId> singular_vertices() const { return singular_vertices_; }
  std::span<const VertexId> kind_change_vertices() const { return kind_change_vertices_; }

  std::size_t curve_count() const { return curves_.size(); }
  IdRange<CurveId> curves() const { return id_range<CurveId>(curve_count()); }
  const SingularCurve& curve(CurveId c) const { return curves_[c.value]; }
  // Edges of curve c in walking order, front to back.
  std::span<const EdgeId> curve_edges(CurveId c) const { return curve_edges_[c.value]; }
  // Vertices of curve c in walking order (edges + 1 for open curves, edges for closed ones).
  std::span<const VertexId> curve_vertices(CurveId c) const { return curve_vertices_[c.value]; }
  CurveId curve_of_edge(EdgeId e) const { return CurveId(curve_of_edge_[e.value]); }  // invalid() off curves

 private:
  detail::SparseIdMap curve_of_edge_;  // most edges are regular
  std::vector<std::uint8_t> vertex_singular_;
  std::vector<EdgeId> irregular_edges_;
  std::vector<VertexId> singular_vertices_;
  std::vector<VertexId> kind_change_vertices_;
  std::vector<SingularCurve> curves_;
  detail::Csr<EdgeId> curve_edges_;
  detail::Csr<VertexId> curve_vertices_;
};

// Whether an edge is irregular by the valence rule alone.
bool is_irregular_edge(const Topology& topo, EdgeId e);

}  // namespace hexproof
