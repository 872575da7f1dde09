#include "validators/edge_valence_checks.h"

#include <gtest/gtest.h>

#include "generators/diagonal_pair.h"
#include "generators/grid.h"
#include "support/test_meshes.h"
#include "validators/report_helpers.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// generators/diagonal_pair.h, worked by hand: 10 vertices and 17 edges (6 in the bottom: the
// square's 4 sides and the diagonal's two halves; 6 in the top; 5 vertical); the vertical edge
// through the midpoint (vertices 4 and 9) has the two vertical faces of the diagonal on either
// side, both shared by the two hexes, so it is off the boundary with a closed fan of two slots;
// every other edge has a boundary face.
TEST(EdgeValenceChecks, DiagonalPairHasOneValence2InteriorEdge) {
  const HexMesh mesh = make_diagonal_pair();
  const Topology topo = Topology::build(mesh);
  ASSERT_EQ(topo.edge_count(), 17u);
  const CheckResult c = interior_valence_2_check(topo);
  ASSERT_EQ(c.count, 1u);
  const auto ends = topo.edge_vertices(EdgeId(static_cast<std::uint32_t>(c.examples[0])));
  EXPECT_EQ(std::min(ends[0].value, ends[1].value), 4u);
  EXPECT_EQ(std::max(ends[0].value, ends[1].value), 9u);
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(c.element, "edge");
  // validate() reports it next to the hex doublet the same two hexes make.
  const ValidationReport r = testing::validate_mesh(mesh, false);
  EXPECT_EQ(testing::check(r, "interior_edge_of_valence_2").count, 1u);
  EXPECT_TRUE(testing::failed_checks(r).contains("hex_doublet"));
}

// Grids and rings of hexes pass; a 2 x 2 x 2 grid's one interior vertex has 6 interior edges,
// each of valence 4.
TEST(EdgeValenceChecks, PassesOnGridsAndRings) {
  for (const HexMesh& m : {make_grid(2, 2, 2), make_grid(3, 1, 2), testing::hex_ring(3), testing::hex_ring(5)}) {
    const Topology topo = Topology::build(m);
    EXPECT_EQ(interior_valence_2_check(topo).count, 0u);
  }
  const HexMesh g = make_grid(2, 2, 2);
  const Topology topo = Topology::build(g);
  std::size_t interior = 0;
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    if (topo.edge_on_boundary(EdgeId(e))) continue;
    ++interior;
    EXPECT_EQ(topo.edge_fan(EdgeId(e)).size(), 4u);
  }
  EXPECT_EQ(interior, 6u);
}

// The shared doublet of the test meshes (two hexes glued along two faces) fails it too.
TEST(EdgeValenceChecks, DoubletFails) {
  const HexMesh m = testing::doublet();
  const Topology topo = Topology::build(m);
  EXPECT_GE(interior_valence_2_check(topo).count, 1u);
}

}  // namespace
}  // namespace hexproof
