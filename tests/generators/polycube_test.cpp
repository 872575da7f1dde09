#include "generators/polycube.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "generators/pillow.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Random polycubes: distinct, face-connected voxels in growth order; voxels x n^3 hexes; a
// valid mesh with a manifold boundary (no voxels meeting only along an edge or at a corner),
// padded or not.
TEST(Polycube, RandomVoxelsGiveValidPolycubes) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    const std::vector<Voxel> v = random_voxels(25, seed);
    EXPECT_EQ(v, random_voxels(25, seed));
    EXPECT_GE(v.size(), 10u);
    EXPECT_LE(v.size(), 25u);
    std::set<Voxel> seen;
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_TRUE(seen.insert(v[i]).second);
      if (i == 0) continue;
      bool touches = false;  // each voxel is a face neighbour of an earlier one
      for (std::size_t j = 0; j < i; ++j) {
        const int d = std::abs(v[i][0] - v[j][0]) + std::abs(v[i][1] - v[j][1]) + std::abs(v[i][2] - v[j][2]);
        touches |= d == 1;
      }
      EXPECT_TRUE(touches) << i;
    }
    for (std::uint32_t n : {1u, 2u}) {
      const HexMesh m = make_polycube(v, n);
      EXPECT_EQ(m.hex_count(), v.size() * n * n * n);
      const Topology t = Topology::build(m);
      const ValidationReport r = validate(m, t);
      EXPECT_TRUE(r.valid()) << format_summary(r);
      const HexMesh p = pad(m);
      const Topology tp = Topology::build(p);
      EXPECT_EQ(p.hex_count(), m.hex_count() + t.boundary_face_count());
      EXPECT_TRUE(validate(p, tp).valid());
    }
  }
  EXPECT_TRUE(random_voxels(0, 1).empty());
}

}  // namespace
}  // namespace hexproof
