// The analysis stages of `hexproof analyze` after validation, run once and kept together, for
// the commands that need all of them at once (explore). Each object lives on the heap and never
// moves: later stages point into earlier ones.
#pragma once

#include <memory>
#include <string>

#include "cli/progress.h"
#include "cli/validated_mesh.h"
#include "reference/base_complex/base_complex.h"
#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/export/explorer_data.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"

namespace hexproof::cli {

struct AnalysisOptions {
  std::string profile = "paper";  // paper | xu2018-code
  double angle_deg = 30.0;        // feature angle of the constraints
  bool no_tags = false;           // ignore the file's feature tags
};

struct AnalysisStages {
  std::string reason;  // non-empty when the mesh is not analysable (then every stage is null)
  std::unique_ptr<SingularityGraph> sing;
  std::unique_ptr<BaseComplex> bc;
  std::unique_ptr<FineDual> dual;
  std::unique_ptr<SheetDecomposition> sheets;
  DualSurfaceAnalyses duals;
  std::unique_ptr<ConstraintReport> constraints;
  std::string summary;  // the text `hexproof analyze` prints
};

// Never throws for a mesh that is not analysable: `reason` says why.
std::unique_ptr<AnalysisStages> run_analysis(const ValidatedMesh& v, const AnalysisOptions& options,
                                             Progress& progress);

// What the explorer page needs from a validated mesh and its stages (both must outlive it).
ExplorerInputs explorer_inputs(const ValidatedMesh& v, const AnalysisStages& stages);

}  // namespace hexproof::cli
