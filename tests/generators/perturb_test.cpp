#include "generators/perturb.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "generators/polycube.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

TEST(Perturb, MovesVerticesAndKeepsEveryScaledJacobianPositive) {
  const HexMesh g = make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 3);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const HexMesh p = perturb(g, 0.4, seed);
    EXPECT_EQ(p.hex_vertices, g.hex_vertices);
    EXPECT_NE(p.coords, g.coords);
    const Topology t = Topology::build(p);
    const ValidationReport r = validate(p, t);
    EXPECT_TRUE(r.valid());
    EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
    EXPECT_LT(r.quality.min_scaled_jacobian, 0.999);  // it really moved
  }
  EXPECT_EQ(perturb(g, 0.4, 9), perturb(g, 0.4, 9));
}

TEST(Mirror, ReflectsAndStaysPositive) {
  const HexMesh g = make_grid(2, 1, 1);
  for (int axis = 0; axis < 3; ++axis) {
    const HexMesh m = mirror(g, axis);
    EXPECT_EQ(m.point(VertexId(1)).x, axis == 0 ? -1.0 : 1.0);
    const Topology t = Topology::build(m);
    const ValidationReport r = validate(m, t);
    EXPECT_TRUE(r.valid());
    EXPECT_EQ(r.quality.inverted, 0u);
  }
  EXPECT_THROW(mirror(g, 3), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
