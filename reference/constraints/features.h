// Geometric features of the boundary quad surface ([SJ08] §3.1.2, Table 1): the
// surfaces, curves and vertices of the solid the mesh stands for, recovered from the mesh
// itself (dihedral angles between neighbouring boundary quads) or from tags the input carries.
// Definitions and the reasons for them: docs/constraints.md.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/edge_chains.h"
#include "reference/common/sparse_id_map.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof {

// Feature tags read from the input (Medit `Ridges` / `Edges` and `Corners`), as vertex ids.
using FeatureTags = FeatureTagSet;

struct FeatureOptions {
  // A boundary edge is a feature when the normals of its two boundary quads differ by more
  // than this angle (degrees). Also the turn at which a curve vertex becomes a corner.
  double angle_deg = 30.0;
  // When set, feature edges and corners come from these tags instead of from angles.
  const FeatureTags* tags = nullptr;
};

struct BoundaryFeatures {
  double angle_deg = 30.0;
  bool from_tags = false;
  std::uint32_t tag_edges_not_on_boundary = 0;  // tagged edges that are no boundary edge of the mesh
  std::uint32_t tag_corners_not_on_boundary = 0;
  std::uint32_t tags_dropped_by_reader = 0;  // FeatureTagSet::dropped

  std::vector<FaceId> boundary_faces;          // increasing id
  detail::SparseIdMap surface_of_face;         // per mesh face; kNone for interior faces
  std::uint32_t surface_count = 0;             // surfaces numbered by their smallest face
  detail::Csr<FaceId> surface_faces;           // per surface, increasing

  std::vector<EdgeId> feature_edges;           // increasing id
  std::vector<std::uint8_t> is_feature_edge;   // per mesh edge
  detail::EdgeChains curves;                   // chains of feature edges between feature vertices;
                                               // curves.chain_of_edge is left empty
  std::vector<VertexId> vertices;              // feature vertices, increasing id
  std::vector<std::uint32_t> feature_valence;  // per feature vertex (parallel to `vertices`)
};

// The two boundary faces at a boundary edge of a manifold mesh (the ends of its open fan).
std::array<FaceId, 2> boundary_faces_of_edge(const Topology& topo, EdgeId e);
// Unit outward normal of a boundary face (cross product of its diagonals); zero when degenerate.
std::array<double, 3> boundary_face_normal(const HexMesh& mesh, const Topology& topo, FaceId f);
// Angle (degrees, 0..180) between the outward normals of the two boundary faces at a boundary
// edge: 0 on a flat part, 90 at a box edge. -1 when a normal is degenerate.
double boundary_edge_turn_deg(const HexMesh& mesh, const Topology& topo, EdgeId e);
// Interior angle of the solid at a boundary edge (degrees, 0..360): 90 at a convex box edge,
// 180 on a flat part, 270 at a concave edge. -1 when a normal is degenerate.
double boundary_edge_interior_deg(const HexMesh& mesh, const Topology& topo, EdgeId e);

namespace detail {
// trace_edge_chains(topo, edges, stop) (chain_of_edge left empty), traced on the given edges
// alone: memory in the number of those edges, not of the mesh's vertices and edges.
EdgeChains trace_feature_curves(const Topology& topo, std::span<const EdgeId> edges, std::span<const std::uint8_t> stop);
}  // namespace detail

// Requires an analysable mesh (require_analysable). Deterministic: no hash order anywhere.
BoundaryFeatures detect_features(const HexMesh& mesh, const Topology& topo, const FeatureOptions& options = {});

}  // namespace hexproof
