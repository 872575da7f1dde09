#include "reference/report/analysis_report.h"

#include "reference/report/constraints_report.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"

namespace hexproof {

nlohmann::json seams_json(const SeamReport& seams) {
  return {{"edges", seams.edges.size()},
          {"edge_list", seams.edges},
          {"vertices", seams.vertices.size()},
          {"vertex_list", seams.vertices},
          {"vertex_fans", seams.vertex_fans}};
}

nlohmann::json analysis_json(const Analysis& a, bool lists, DeferredJson* deferred) {
  nlohmann::json doc = to_json(a.validation());
  if (a.options().last_stage == AnalysisStage::kValidation) return doc;
  if (!a.analysed()) {
    doc["analysis"] = {{"done", false}, {"reason", a.refusal()}};
    if (!a.seams().empty()) doc["analysis"]["seams"] = seams_json(a.seams());
    return doc;
  }
  doc["analysis"] = {{"done", true}};
  doc["singularities"] = singularities_json(a.topology(), a.singularities(), lists, deferred);
  doc["base_complex"] = base_complex_json(a.topology(), a.base_complex(), lists, deferred);
  if (a.has(AnalysisStage::kSheets)) {
    doc["dual"] = dual_json(a.fine_dual(), lists, deferred);
    add_sheet_sections(doc, a.sheets(), lists, deferred);
  }
  if (a.has(AnalysisStage::kDualSurfaces)) doc["dual_surfaces"] = dual_surfaces_json(a.dual_surfaces(), lists, deferred);
  if (a.has(AnalysisStage::kConstraints)) doc["constraints"] = constraints_to_json(a.topology(), a.constraints(), lists, deferred);
  return doc;
}

std::string analysis_summary(const Analysis& a) {
  std::string s = "mesh: " + std::to_string(a.mesh().vertex_count()) + " vertices, " +
                  std::to_string(a.mesh().hex_count()) + " hexes, " +
                  (a.validation().valid() ? "valid" : "INVALID (see hexproof validate)") + "\n";
  if (!a.has(AnalysisStage::kStructure)) return s;
  s += structure_summary(a.topology(), a.singularities(), a.base_complex());
  if (a.has(AnalysisStage::kSheets)) s += sheets_summary(a.fine_dual(), a.sheets());
  if (a.has(AnalysisStage::kDualSurfaces)) s += dual_surfaces_summary(a.dual_surfaces());
  if (a.has(AnalysisStage::kConstraints)) s += constraints_summary(a.constraints());
  return s;
}

}  // namespace hexproof
