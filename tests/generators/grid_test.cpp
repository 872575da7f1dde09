#include "generators/grid.h"

#include <gtest/gtest.h>

#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Both warps move points (quality drops below a perfect 1) but keep every hex untangled.
TEST(Grid, WarpsKeepTheGridValid) {
  for (GridWarp w : {GridWarp::kAffine, GridWarp::kSmooth}) {
    const HexMesh m = warp_grid(make_grid(9, 7, 5), w);
    EXPECT_EQ(m.hex_vertices, make_grid(9, 7, 5).hex_vertices);
    const Topology t = Topology::build(m);
    const ValidationReport r = validate(m, t);
    EXPECT_TRUE(r.valid());
    EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
    EXPECT_LT(r.quality.min_scaled_jacobian, 0.999);
  }
}

// Grids of several sizes validate, with and without each warp.
TEST(Grid, ManySizesAndWarpsValidate) {
  for (std::uint32_t n = 1; n <= 4; ++n) {
    for (GridWarp w : {GridWarp::kNone, GridWarp::kAffine, GridWarp::kSmooth}) {
      const HexMesh m = warp_grid(make_grid(n, n + 1, 2), w);
      const Topology t = Topology::build(m);
      EXPECT_TRUE(validate(m, t).valid()) << n;
    }
  }
}

}  // namespace
}  // namespace hexproof
