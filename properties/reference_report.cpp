#include "properties/reference_report.h"

#include "reference/base_complex/base_complex.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/errors.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/analysable.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

namespace hexproof::properties {

nlohmann::json reference_report(const HexMesh& mesh, MetricProfile profile) {
  const Topology topo = Topology::build(mesh);
  nlohmann::json doc = to_json(validate(mesh, topo));
  try {
    require_analysable(mesh, topo);
  } catch (const InvalidMeshError& e) {
    doc["analysis"] = {{"done", false}, {"reason", e.what()}};
    return doc;
  }
  const SingularityGraph sing = SingularityGraph::build(topo);
  const BaseComplex bc = BaseComplex::build(topo, sing);
  const FineDual dual = FineDual::build(topo);
  const SheetDecomposition sheets(bc, profile);
  doc["analysis"] = {{"done", true}};
  doc["singularities"] = singularities_json(topo, sing);
  doc["base_complex"] = base_complex_json(topo, bc);
  doc["dual"] = dual_json(dual);
  add_sheet_sections(doc, sheets);
  return doc;
}

}  // namespace hexproof::properties
