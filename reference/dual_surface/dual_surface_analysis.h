// The multi-level structure below one base-complex sheet ([Xu18] Fig. 6 and 11): its dual
// surface, the surface's 2D base complex, the chords with their relations, matrix and main
// chords (the same SheetDecomposition that serves the 3D sheets, run on the 2D complex), the
// chord skeletons, and the complexity value of the dual surface.
#pragma once

#include <memory>
#include <vector>

#include "reference/base_complex/base_complex.h"
#include "reference/dual_surface/chord_skeletons.h"
#include "reference/dual_surface/dual_surface.h"
#include "reference/dual_surface/quad_base_complex.h"
#include "reference/sheets/sheet_decomposition.h"

namespace hexproof {

class DualSurfaceAnalysis {
 public:
  DualSurfaceAnalysis(DualSurface dual, MetricProfile profile);
  DualSurfaceAnalysis(const DualSurfaceAnalysis&) = delete;  // chords see complex's arrays
  DualSurfaceAnalysis& operator=(const DualSurfaceAnalysis&) = delete;

  const DualSurface& dual() const { return dual_; }
  const QuadBaseComplex& complex() const { return complex_; }
  const ChordDecomposition& chords() const { return chords_; }
  const ChordSkeletons& skeletons() const { return skeletons_; }
  // ||M||_F of the main chords' matrix: the dual surface's complexity ([Xu18] §4.4).
  double complexity() const { return chords_.main().main_metrics.frobenius; }

 private:
  DualSurface dual_;
  QuadBaseComplex complex_;
  ChordDecomposition chords_;
  ChordSkeletons skeletons_;
};

// One analysis per base-complex sheet, in sheet order.
std::vector<std::unique_ptr<DualSurfaceAnalysis>> analyse_dual_surfaces(const HexMesh& mesh, const Topology& topo,
                                                                        const BaseComplex& bc,
                                                                        const SheetDecomposition& sheets);

}  // namespace hexproof
