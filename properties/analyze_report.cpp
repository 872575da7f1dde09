#include "properties/analyze_report.h"

#include "reference/base_complex/base_complex.h"
#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/report/constraints_report.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/analysable.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

namespace hexproof::properties {

nlohmann::json analyze_report(const std::filesystem::path& path, const std::string& file, MetricProfile profile) {
  const ReadResult r = read_mesh(path);
  const Topology topo = Topology::build(r.mesh);
  nlohmann::json doc = to_json(validate(r.mesh, topo));
  doc["file"] = file;
  doc["format"] = r.info.format_detail.empty() ? format_name(r.info.format) : r.info.format_detail;
  try {
    require_analysable(r.mesh, topo);
  } catch (const InvalidMeshError& e) {
    doc["analysis"] = {{"done", false}, {"reason", e.what()}};
    return doc;
  }
  const SingularityGraph sing = SingularityGraph::build(topo);
  const BaseComplex bc = BaseComplex::build(topo, sing);
  const FineDual dual = FineDual::build(topo);
  const SheetDecomposition sheets(bc, profile);
  const DualSurfaceAnalyses duals = analyse_dual_surfaces(r.mesh, topo, bc, sheets);
  ConstraintOptions constraint_options;  // analyze's defaults: 30 degrees, the file's tags when it has some
  if (r.mesh.feature_tags) constraint_options.features.tags = &*r.mesh.feature_tags;
  const ConstraintReport constraints = measure_constraints(r.mesh, topo, dual, constraint_options);
  doc["analysis"] = {{"done", true}};
  doc["singularities"] = singularities_json(topo, sing);
  doc["base_complex"] = base_complex_json(topo, bc);
  doc["dual"] = dual_json(dual);
  add_sheet_sections(doc, sheets);
  doc["dual_surfaces"] = dual_surfaces_json(duals);
  doc["constraints"] = constraints_to_json(topo, constraints);
  return doc;
}

}  // namespace hexproof::properties
