#include "cli/analysis_stages.h"

#include <filesystem>

#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/mesh/errors.h"
#include "reference/report/constraints_report.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"
#include "reference/topology/analysable.h"

namespace hexproof::cli {

std::unique_ptr<AnalysisStages> run_analysis(const ValidatedMesh& v, const AnalysisOptions& options,
                                             Progress& progress) {
  auto out = std::make_unique<AnalysisStages>();
  const HexMesh& mesh = v.read.mesh;
  const Topology& topo = v.topo;
  try {
    require_analysable(mesh, topo);
  } catch (const InvalidMeshError& e) {
    out->reason = e.what();
    out->summary = "file: " + v.path + "\n" + format_summary(v.report);
    return out;
  }
  progress.begin("singularities");
  out->sing = std::make_unique<SingularityGraph>(SingularityGraph::build(topo));
  progress.end();
  progress.begin("base complex");
  out->bc = std::make_unique<BaseComplex>(BaseComplex::build(topo, *out->sing));
  progress.end();
  progress.begin("dual sheets and chords");
  out->dual = std::make_unique<FineDual>(FineDual::build(topo));
  progress.end();
  progress.begin("base-complex sheets, relations, main sheets");
  out->sheets = std::make_unique<SheetDecomposition>(*out->bc, profile_from_name(options.profile));
  progress.end();
  progress.begin("dual surfaces, 2D base complexes, chords, main chords");
  out->duals = analyse_dual_surfaces(mesh, topo, *out->bc, *out->sheets);
  progress.end();
  progress.begin("constraints");
  ConstraintOptions constraint_options;
  constraint_options.features.angle_deg = options.angle_deg;
  if (mesh.feature_tags && !options.no_tags) constraint_options.features.tags = &*mesh.feature_tags;
  out->constraints = std::make_unique<ConstraintReport>(measure_constraints(mesh, topo, *out->dual, constraint_options));
  progress.end();
  out->summary = "file: " + v.path + "\nmesh: " + std::to_string(mesh.vertex_count()) + " vertices, " +
                 std::to_string(mesh.hex_count()) + " hexes, " +
                 (v.report.valid() ? "valid" : "INVALID (see hexproof validate)") + "\n" +
                 structure_summary(topo, *out->sing, *out->bc) + sheets_summary(*out->dual, *out->sheets) +
                 dual_surfaces_summary(out->duals) + constraints_summary(*out->constraints);
  return out;
}

ExplorerInputs explorer_inputs(const ValidatedMesh& v, const AnalysisStages& stages) {
  ExplorerInputs in;
  in.title = std::filesystem::path(v.path).filename().string();
  in.summary = stages.summary;
  in.reason = stages.reason;
  in.validation_json = v.json();
  in.mesh = &v.read.mesh;
  in.topo = &v.topo;
  if (stages.reason.empty()) {
    in.sing = stages.sing.get();
    in.bc = stages.bc.get();
    in.dual = stages.dual.get();
    in.sheets = stages.sheets.get();
    in.duals = &stages.duals;
    in.constraints = stages.constraints.get();
  }
  return in;
}

}  // namespace hexproof::cli
