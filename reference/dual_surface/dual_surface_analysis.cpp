#include "reference/dual_surface/dual_surface_analysis.h"

#include <tbb/parallel_for.h>

namespace hexproof {

DualSurfaceAnalysis::DualSurfaceAnalysis(DualSurface dual, MetricProfile profile)
    : dual_(std::move(dual)),
      complex_(QuadBaseComplex::build(dual_.surface)),
      chords_(complex_.cell_view(), profile),
      skeletons_(chord_skeletons(dual_.surface, complex_, chords_.sheets())) {}

std::vector<std::unique_ptr<DualSurfaceAnalysis>> analyse_dual_surfaces(const HexMesh& mesh, const Topology& topo,
                                                                        const BaseComplex& bc,
                                                                        const SheetDecomposition& sheets) {
  // Every sheet's surface is independent of the others' (its inputs are read-only): they are
  // built in parallel, each into its own slot, so the result is the same for any thread count.
  std::vector<std::unique_ptr<DualSurfaceAnalysis>> out(sheets.sheets().sheet_count());
  const std::vector<std::uint32_t> link_position = sheet_link_positions(bc, sheets.sheets());
  tbb::parallel_for(std::uint32_t{0}, static_cast<std::uint32_t>(out.size()), [&](std::uint32_t s) {
    out[s] = std::make_unique<DualSurfaceAnalysis>(
        build_dual_surface(mesh, topo, bc, sheets.sheets(), SheetId(s), link_position), sheets.profile());
  });
  return out;
}

}  // namespace hexproof
