#include "properties/mesh_analysis.h"

#include "reference/mesh/errors.h"

namespace hexproof::properties {

MeshAnalysis::MeshAnalysis(Analysis an)
    : analysis(std::move(an)),
      mesh(analysis.mesh()),
      topo(analysis.topology()),
      sing(analysis.singularities()),
      bc(analysis.base_complex()),
      dual(analysis.fine_dual()),
      sheets(&analysis.sheets()),
      duals(analysis.dual_surfaces()) {}

std::unique_ptr<MeshAnalysis> analyse_mesh(HexMesh mesh, MetricProfile profile) {
  AnalysisOptions options;
  options.profile = profile;
  options.last_stage = AnalysisStage::kDualSurfaces;
  options.validate = false;
  Analysis an = analyze(std::move(mesh), options);
  if (!an.analysed()) throw InvalidMeshError(an.refusal());
  return std::make_unique<MeshAnalysis>(std::move(an));
}

}  // namespace hexproof::properties
