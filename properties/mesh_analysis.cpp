#include "properties/mesh_analysis.h"

#include "reference/topology/analysable.h"

namespace hexproof::properties {

std::unique_ptr<MeshAnalysis> analyse_mesh(HexMesh mesh, MetricProfile profile) {
  auto a = std::make_unique<MeshAnalysis>();
  a->mesh = std::move(mesh);
  a->topo = Topology::build(a->mesh);
  require_analysable(a->mesh, a->topo);
  a->sing = SingularityGraph::build(a->topo);
  a->bc = BaseComplex::build(a->topo, a->sing);
  a->dual = FineDual::build(a->topo);
  a->sheets.emplace(a->bc, profile);
  a->duals = analyse_dual_surfaces(a->mesh, a->topo, a->bc, *a->sheets);
  return a;
}

}  // namespace hexproof::properties
