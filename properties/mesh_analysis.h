// Every stage of the structure analysis of one mesh, for the property checks: a hexproof::Analysis
// (the pipeline's entry point) with short names for its stages. The names are references into
// the Analysis's own heap block, which stays put when the bundle moves.
#pragma once

#include <memory>
#include <vector>

#include "reference/analysis/analysis.h"

namespace hexproof::properties {

struct MeshAnalysis {
  explicit MeshAnalysis(Analysis analysis);
  MeshAnalysis(const MeshAnalysis&) = delete;
  MeshAnalysis& operator=(const MeshAnalysis&) = delete;

  Analysis analysis;
  const HexMesh& mesh;
  const Topology& topo;
  const SingularityGraph& sing;
  const BaseComplex& bc;
  const FineDual& dual;
  const SheetDecomposition* sheets;                                 // never null
  const std::vector<std::unique_ptr<DualSurfaceAnalysis>>& duals;  // one per base-complex sheet
};

// Everything up to the dual surfaces (no validity checks, no constraints). Throws
// InvalidMeshError (the Analysis's refusal) when the structure is not defined on the mesh.
std::unique_ptr<MeshAnalysis> analyse_mesh(HexMesh mesh, MetricProfile profile = MetricProfile::kPaper);

}  // namespace hexproof::properties
