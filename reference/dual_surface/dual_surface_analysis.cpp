#include "reference/dual_surface/dual_surface_analysis.h"

namespace hexproof {

DualSurfaceAnalysis::DualSurfaceAnalysis(DualSurface dual, MetricProfile profile)
    : dual_(std::move(dual)),
      complex_(QuadBaseComplex::build(dual_.surface)),
      chords_(complex_.cell_view(), profile),
      skeletons_(chord_skeletons(dual_.surface, complex_, chords_.sheets())) {}

std::vector<std::unique_ptr<DualSurfaceAnalysis>> analyse_dual_surfaces(const HexMesh& mesh, const Topology& topo,
                                                                        const BaseComplex& bc,
                                                                        const SheetDecomposition& sheets) {
  std::vector<std::unique_ptr<DualSurfaceAnalysis>> out;
  out.reserve(sheets.sheets().sheet_count());
  for (std::uint32_t s = 0; s < sheets.sheets().sheet_count(); ++s) {
    out.push_back(std::make_unique<DualSurfaceAnalysis>(build_dual_surface(mesh, topo, bc, sheets.sheets(), s),
                                                        sheets.profile()));
  }
  return out;
}

}  // namespace hexproof
