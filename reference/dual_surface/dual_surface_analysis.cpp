#include "reference/dual_surface/dual_surface_analysis.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <numeric>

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
  // Largest first (by visits, ties by id), one surface per task: a big surface costs up to a
  // tenth of the stage (genus3.vtk), and started last it would leave the other threads idle.
  const BaseComplexSheets& classes = sheets.sheets();
  std::vector<std::unique_ptr<DualSurfaceAnalysis>> out(classes.sheet_count());
  const SheetLinkTable link_table = sheet_link_table(mesh, topo, bc, classes);
  std::vector<std::uint32_t> by_size(out.size());
  std::iota(by_size.begin(), by_size.end(), 0u);
  std::stable_sort(by_size.begin(), by_size.end(), [&](std::uint32_t a, std::uint32_t b) {
    return classes.visits(SheetId(a)).size() > classes.visits(SheetId(b)).size();
  });
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, by_size.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const SheetId s(by_size[i]);
          out[s.value] = std::make_unique<DualSurfaceAnalysis>(
              build_dual_surface(mesh, topo, bc, classes, s, link_table), sheets.profile());
        }
      },
      tbb::simple_partitioner());
  return out;
}

}  // namespace hexproof
