#include "properties/reference_report.h"

#include "reference/analysis/analysis.h"
#include "reference/report/analysis_report.h"

namespace hexproof::properties {

nlohmann::json reference_report(const HexMesh& mesh, MetricProfile profile) {
  AnalysisOptions options;
  options.profile = profile;
  options.last_stage = AnalysisStage::kConstraints;  // dual surfaces and constraints are compared too
  return analysis_json(analyze(mesh, options));
}

}  // namespace hexproof::properties
