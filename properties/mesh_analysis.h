// Every stage of the structure analysis of one mesh, held together for the property checks
// (the Topology views the mesh, and the decomposition points into itself, so the bundle lives
// behind a unique_ptr and never moves).
#pragma once

#include <memory>
#include <optional>

#include "reference/base_complex/base_complex.h"
#include "reference/dual/fine_dual.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

struct MeshAnalysis {
  HexMesh mesh;
  Topology topo;
  SingularityGraph sing;
  BaseComplex bc;
  FineDual dual;
  std::optional<SheetDecomposition> sheets;                 // always set by analyse_mesh
  std::vector<std::unique_ptr<DualSurfaceAnalysis>> duals;  // one per base-complex sheet

  MeshAnalysis() = default;
  MeshAnalysis(const MeshAnalysis&) = delete;
  MeshAnalysis& operator=(const MeshAnalysis&) = delete;
};

// Throws InvalidMeshError (require_analysable) when the structure is not defined on the mesh.
std::unique_ptr<MeshAnalysis> analyse_mesh(HexMesh mesh, MetricProfile profile = MetricProfile::kPaper);

}  // namespace hexproof::properties
