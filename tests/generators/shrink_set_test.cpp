// Shrink sets from regions of space, and the centroid they are decided by.
#include "generators/shrink_set.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

TEST(ShrinkSet, CentroidOfAHexThatExistsAndOfOneThatDoesNot) {
  const HexMesh m = make_grid(2, 1, 1);
  const Point3 c = hex_centroid(m, HexId(1));
  EXPECT_DOUBLE_EQ(c.x, 1.5);
  EXPECT_DOUBLE_EQ(c.y, 0.5);
  EXPECT_DOUBLE_EQ(c.z, 0.5);
  EXPECT_THROW(hex_centroid(m, HexId(2)), UsageError);
}

TEST(ShrinkSet, BoxAndSphereSelectByCentroid) {
  const HexMesh m = make_grid(2, 1, 1);
  EXPECT_EQ(hexes_in_box(m, {1, 0, 0, 2, 1, 1}), (std::vector<std::uint8_t>{0, 1}));
  EXPECT_EQ(hexes_in_sphere(m, {0.5, 0.5, 0.5}, 0.0), (std::vector<std::uint8_t>{1, 0}));
  EXPECT_THROW(hexes_in_box(m, {1, 0, 0, 0, 1, 1}), UsageError);
  EXPECT_THROW(hexes_in_sphere(m, {0, 0, 0}, -1.0), UsageError);
}

}  // namespace
}  // namespace hexproof::generators
