// make_slit_grid's parameters: a plane that misses the grid or a slit too shallow to have a
// mouth and a tip is a caller's mistake (UsageError), not a mesh the seam tests could use.
#include "generators/slit.h"

#include <gtest/gtest.h>

#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

TEST(SlitGrid, APlaneOutsideTheGridIsAUsageError) {
  EXPECT_THROW(make_slit_grid(4, 3, 1, 0, 2), UsageError);
  EXPECT_THROW(make_slit_grid(4, 3, 1, 4, 2), UsageError);
}

TEST(SlitGrid, ADepthOutsideTwoToNyIsAUsageError) {
  EXPECT_THROW(make_slit_grid(4, 3, 1, 2, 1), UsageError);
  EXPECT_THROW(make_slit_grid(4, 3, 1, 2, 4), UsageError);
}

// The largest allowed depth still builds: ny + 1 = 4 plane vertices per z level, of which the
// depth - 1 = 2 strictly inside 0 < y < 3 are copied, on both of the nz + 1 = 2 levels.
TEST(SlitGrid, TheBoundsThemselvesAreAccepted) {
  const HexMesh m = make_slit_grid(4, 3, 1, 2, 3);
  EXPECT_EQ(m.hex_count(), 12u);
  EXPECT_EQ(m.vertex_count(), 5u * 4u * 2u + 2u * 2u);
}

}  // namespace
}  // namespace hexproof::generators
