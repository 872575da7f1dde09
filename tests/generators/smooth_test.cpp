// smooth_vertices checks what it is given: the topology must be the mesh's and every vertex id
// must exist, since both index arrays directly.
#include "generators/smooth.h"

#include <gtest/gtest.h>

#include <vector>

#include "generators/grid.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"

namespace hexproof::generators {
namespace {

TEST(Smooth, AVertexThatDoesNotExistIsAUsageError) {
  HexMesh m = make_grid(2, 2, 2);
  const Topology topo = Topology::build(m);
  const std::vector<std::uint32_t> bad{13, 27};  // the grid has 27 vertices: 0..26
  EXPECT_THROW(smooth_vertices(m, topo, bad, 1), UsageError);
  EXPECT_THROW(min_scaled_jacobian_at(m, topo, 27), UsageError);
}

TEST(Smooth, ATopologyOfAnotherMeshIsAUsageError) {
  HexMesh m = make_grid(2, 2, 2);
  const HexMesh other = make_grid(1, 1, 1);
  const Topology wrong = Topology::build(other);
  const std::vector<std::uint32_t> centre{13};
  EXPECT_THROW(smooth_vertices(m, wrong, centre, 1), UsageError);
}

// The centre of a 2 x 2 x 2 grid already sits at the average of its six neighbours: the move
// is kept (every hex stays a unit cube) and the point does not change.
TEST(Smooth, TheCentreOfAGridStaysWhereItIs) {
  HexMesh m = make_grid(2, 2, 2);
  const Topology topo = Topology::build(m);
  const std::vector<std::uint32_t> centre{13};
  EXPECT_EQ(smooth_vertices(m, topo, centre, 1), 1u);
  EXPECT_EQ(m.coords[3 * 13], 1.0);
  EXPECT_EQ(m.coords[3 * 13 + 1], 1.0);
  EXPECT_EQ(m.coords[3 * 13 + 2], 1.0);
  EXPECT_DOUBLE_EQ(min_scaled_jacobian_at(m, topo, 13), 1.0);
}

}  // namespace
}  // namespace hexproof::generators
