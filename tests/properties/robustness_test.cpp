// Corrupted meshes never crash the pipeline: random vertex-id corruptions of small meshes go
// through topology, validation and, when analysable, the whole structure analysis. Failing
// with an exception is allowed (InvalidMeshError and the like); crashing, hanging or tripping
// the sanitizers is not (CI runs this under ASan and UBSan).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "generators/polycube.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/errors.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/topology/analysable.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

struct Corruption {
  std::uint32_t position;  // index into hex_vertices (mod its size)
  std::uint32_t vertex;    // new vertex id (mod the vertex count)
};

RC_GTEST_PROP(Robustness, CorruptedMeshesNeverCrashThePipeline, ()) {
  const auto voxels = *rc::gen::inRange(1, 5);
  std::vector<Voxel> v;
  for (int i = 0; i < voxels; ++i) v.push_back({i % 2, i / 2, 0});
  HexMesh m = make_polycube(v, static_cast<std::uint32_t>(*rc::gen::inRange(1, 3)));
  const auto corruptions = *rc::gen::container<std::vector<Corruption>>(
      rc::gen::build<Corruption>(rc::gen::set(&Corruption::position, rc::gen::arbitrary<std::uint32_t>()),
                                 rc::gen::set(&Corruption::vertex, rc::gen::arbitrary<std::uint32_t>())));
  for (const Corruption& c : corruptions) {
    m.hex_vertices[c.position % m.hex_vertices.size()] = c.vertex % static_cast<std::uint32_t>(m.vertex_count());
  }
  const Topology topo = Topology::build(m);
  const ValidationReport report = validate(m, topo);
  RC_ASSERT(report.hexes == m.hex_count());
  try {
    require_analysable(m, topo);
  } catch (const InvalidMeshError&) {
    RC_SUCCEED("refused as not analysable");
  }
  try {
    const SingularityGraph sing = SingularityGraph::build(topo);
    const BaseComplex bc = BaseComplex::build(topo, sing);
    const FineDual dual = FineDual::build(topo);
    const SheetDecomposition d(bc, MetricProfile::kPaper);
    RC_ASSERT(d.main().all_metrics.members.size() == d.sheets().sheet_count());
  } catch (const std::logic_error&) {
    RC_SUCCEED("an inconsistency reported as an exception");
  }
}

}  // namespace
}  // namespace hexproof
