// The surfaces `hexproof fuzz --input surface` writes (with CGAL's writers) read back with
// hexproof's own surface readers as CGAL's reader reads them: .off and .obj give the same
// triangles as the .ply CGAL reads, and .stl the same triangles up to its float precision.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "generators/random.h"
#include "generators/surface_reader.h"
#include "properties/fuzz_inputs.h"
#include "support/test_meshes.h"

namespace hexproof::properties {
namespace {

using generators::TriangleSurface;

TEST(SurfaceRoundTrip, WhatCgalWritesReadsAsCgalReadsIt) {
  const auto dir = std::filesystem::temp_directory_path() / "hexproof-surface-round-trip";
  std::filesystem::create_directories(dir);
  generators::SplitMix64 rng(20261218);
  for (int round = 0; round < 6; ++round) {
    const SurfaceRecipe recipe = random_surface_recipe(rng);
    SCOPED_TRACE(describe(recipe));
    const TriangleSurface built = build_surface(recipe);
    for (const char* ext : {".ply", ".off", ".obj", ".stl"}) write_surface(built, dir / (std::string("s") + ext));
    const TriangleSurface by_cgal = generators::read_surface(dir / "s.ply");
    ASSERT_GE(built.triangles.size(), 20u);
    ASSERT_EQ(by_cgal.triangles.size(), built.triangles.size());
    for (const char* ext : {".off", ".obj"}) {
      const TriangleSurface ours = generators::read_surface(dir / (std::string("s") + ext));
      EXPECT_EQ(ours.points, by_cgal.points) << ext;
      EXPECT_EQ(ours.triangles, by_cgal.triangles) << ext;
    }
    // STL stores corners as floats and merges equal ones back into points.
    const TriangleSurface stl = generators::read_surface(dir / "s.stl");
    ASSERT_EQ(stl.triangles.size(), by_cgal.triangles.size());
    ASSERT_EQ(stl.points.size(), by_cgal.points.size());
    double worst = 0;
    for (std::size_t t = 0; t < stl.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        for (int c = 0; c < 3; ++c) {
          worst = std::max(worst, std::abs(stl.points[3 * stl.triangles[t][k] + c] -
                                           by_cgal.points[3 * by_cgal.triangles[t][k] + c]));
        }
      }
    }
    EXPECT_LT(worst, 1e-5);
  }
}

}  // namespace
}  // namespace hexproof::properties
