// The built-in surfaces refuse parameters that would give no surface, a self-intersecting one
// (a torus with r >= R) or an unbounded amount of memory (a sphere split 20 times).
#include "generators/surfaces.h"

#include <gtest/gtest.h>

#include <limits>

#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

TEST(Surfaces, SphereLevelsAreBounded) {
  EXPECT_THROW(sphere_surface(-1), UsageError);
  EXPECT_THROW(sphere_surface(kMaxSphereLevels + 1), UsageError);
  // Level 0 is the icosahedron itself; each level splits every triangle into 4.
  EXPECT_EQ(sphere_surface(0).triangles.size(), 20u);
  EXPECT_EQ(sphere_surface(1).triangles.size(), 80u);
}

TEST(Surfaces, EllipsoidAxesMustBePositive) {
  EXPECT_THROW(ellipsoid_surface(0, 1, 1), UsageError);
  EXPECT_THROW(ellipsoid_surface(1, -1, 1), UsageError);
  EXPECT_THROW(ellipsoid_surface(1, 1, std::numeric_limits<double>::infinity()), UsageError);
  EXPECT_EQ(ellipsoid_surface(2, 1, 0.5, 0).points.size(), 36u);
}

TEST(Surfaces, TorusNeedsTubeInsideItsRadiusAndEnoughSamples) {
  EXPECT_THROW(torus_surface(1.0, 1.0), UsageError);
  EXPECT_THROW(torus_surface(1.0, 0.0), UsageError);
  EXPECT_THROW(torus_surface(2.0, 0.5, 2, 12), UsageError);
  EXPECT_THROW(torus_surface(2.0, 0.5, 12, 2), UsageError);
  // nu x nv samples, two triangles per sample.
  EXPECT_EQ(torus_surface(2.0, 0.5, 3, 3).triangles.size(), 18u);
}

}  // namespace
}  // namespace hexproof::generators
