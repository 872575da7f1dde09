// The stages built from a Topology alone check their precondition themselves: on a mesh that
// require_analysable would refuse, SingularityGraph, FineDual and BaseComplex throw
// InvalidMeshError naming the stage and the first offender, instead of computing on it.
#include "reference/common/manifold_precondition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>

#include "generators/grid.h"
#include "reference/base_complex/base_complex.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/errors.h"
#include "reference/singularity/singularity_graph.h"
#include "support/test_meshes.h"

using namespace hexproof::detail;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// The message of the InvalidMeshError `f` throws, or "" when it throws none.
std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidMeshError& e) {
    return e.what();
  }
  return {};
}

void expect_every_stage_refuses(const HexMesh& mesh, const std::string& problem) {
  const Topology topo = Topology::build(mesh);
  const std::string sing = refusal([&] { SingularityGraph::build(topo); });
  EXPECT_EQ(sing.rfind("the singularity graph requires a manifold mesh: ", 0), 0u) << sing;
  EXPECT_NE(sing.find(problem), std::string::npos) << sing;
  const std::string dual = refusal([&] { FineDual::build(topo); });
  EXPECT_EQ(dual.rfind("the fine dual requires a manifold mesh: ", 0), 0u) << dual;
  EXPECT_NE(dual.find(problem), std::string::npos) << dual;
  // The base complex checks on its own too: given any singularity graph (one of a sound mesh
  // here, since this mesh's cannot be built), it refuses the topology first.
  const HexMesh cube = make_grid(1, 1, 1);
  const Topology cube_topo = Topology::build(cube);
  const SingularityGraph cube_sing = SingularityGraph::build(cube_topo);
  const std::string bc = refusal([&] { BaseComplex::build(topo, cube_sing); });
  EXPECT_EQ(bc.rfind("the base complex requires a manifold mesh: ", 0), 0u) << bc;
  EXPECT_NE(bc.find(problem), std::string::npos) << bc;
}

TEST(ManifoldPrecondition, FaceOnThreeHexes) {
  expect_every_stage_refuses(testing::three_hexes_on_one_face(), "is shared by 3 hexes");
}

TEST(ManifoldPrecondition, EdgeWithTwoFans) {
  expect_every_stage_refuses(testing::cubes_sharing_edge(), "do not form a single fan");
}

TEST(ManifoldPrecondition, HexWithARepeatedVertex) {
  HexMesh m = testing::single_hex();
  m.hex_vertices[6] = m.hex_vertices[0];
  expect_every_stage_refuses(m, "hex 0 has a repeated vertex (" + std::to_string(m.hex_vertices[0]) + ")");
}

// The hexes are checked in parallel blocks: of several degenerate hexes far apart in a large
// grid, the first (smallest id) is named, with its smallest repeated vertex.
TEST(ManifoldPrecondition, NamesTheFirstOfSeveralHexesWithARepeatedVertex) {
  HexMesh m = make_grid(40, 30, 30);  // 36,000 hexes: more than two blocks of the check
  for (const std::uint32_t h : {35'000u, 20'001u, 30'000u}) {
    m.hex_vertices[8 * h + 5] = m.hex_vertices[8 * h + 7];
    m.hex_vertices[8 * h + 3] = m.hex_vertices[8 * h + 1];
  }
  const std::uint32_t a = m.hex_vertices[8 * 20'001 + 1], b = m.hex_vertices[8 * 20'001 + 7];
  const Topology topo = Topology::build(m);
  const std::string why = refusal([&] { require_manifold_topology(topo, "x"); });
  EXPECT_EQ(why, "x requires a manifold mesh: hex 20001 has a repeated vertex (" + std::to_string(std::min(a, b)) + ")");
}

// A pinched vertex (two cubes touching at a corner) has manifold edges and faces: every stage
// accepts it, as require_analysable does.
TEST(ManifoldPrecondition, APinchedVertexIsAccepted) {
  const HexMesh m = testing::cubes_sharing_vertex();
  const Topology topo = Topology::build(m);
  EXPECT_NO_THROW(require_manifold_topology(topo, "x"));
  const SingularityGraph sing = SingularityGraph::build(topo);
  EXPECT_NO_THROW(BaseComplex::build(topo, sing));
  EXPECT_NO_THROW(FineDual::build(topo));
}

// The base complex also refuses a singularity graph of another mesh, before indexing it.
TEST(ManifoldPrecondition, BaseComplexRefusesAnotherMeshsGraph) {
  const HexMesh small = make_grid(1, 1, 1), large = make_grid(2, 1, 1);
  const Topology a = Topology::build(small), b = Topology::build(large);
  const SingularityGraph sing_b = SingularityGraph::build(b);
  EXPECT_THROW(BaseComplex::build(a, sing_b), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
