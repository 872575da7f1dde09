#include "cli/explorer_output.h"

#include <cstdio>

#include <tbb/parallel_invoke.h>

#include "cli/explorer_template.h"
#include "reference/export/explorer_page.h"
#include "validators/validation_report.h"

using namespace hexproof::validators;

namespace hexproof::cli {

ExplorerInputs explorer_inputs(const AnalyzedMesh& m) {
  const Analysis& an = m.analysis;
  ExplorerInputs in;
  in.title = std::filesystem::path(m.path).filename().string();
  in.reason = an.refusal();
  // Two independent texts of a millisecond each, side by side.
  tbb::parallel_invoke([&] { in.summary = m.summary(); },
                       [&] { in.validation_json = m.with_source(to_json(an.validation())); });
  in.mesh = &an.mesh();
  in.topo = &an.topology();
  if (an.has(AnalysisStage::kConstraints)) {
    in.sing = &an.singularities();
    in.bc = &an.base_complex();
    in.dual = &an.fine_dual();
    in.sheets = &an.sheets();
    in.duals = &an.dual_surfaces();
    in.constraints = &an.constraints();
  }
  return in;
}

void explorer_head_start(AnalysisOptions& options, ExplorerHeadStart& head_start) {
  if (!explorer_available()) return;
  options.beside_constraints = [&head_start](const Topology& topo, const BaseComplex& bc,
                                             const DualSurfaceAnalyses& duals) -> std::function<void()> {
    head_start.start(topo, bc, duals);
    return [&head_start] { head_start.wait(); };
  };
}

bool write_explorer_file(const AnalyzedMesh& m, const std::filesystem::path& path, ExplorerHeadStart* head_start,
                         bool derive) {
  if (!explorer_available()) {
    std::fprintf(stderr, "hexproof: note: built without the explorer (HEXPROOF_EXPLORER=OFF), no %s\n",
                 path.string().c_str());
    return false;
  }
  ExplorerInputs in = explorer_inputs(m);
  in.derive = derive;
  write_explorer_page(explorer_template(), explorer_data(in, head_start), path);
  return true;
}

}  // namespace hexproof::cli
