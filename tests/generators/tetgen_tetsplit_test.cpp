#include "generators/tetgen_tetsplit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "generators/surface_reader.h"
#include "reference/mesh/errors.h"
#include "support/test_meshes.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Each built-in surface: TetGen's tets split into 4 hexes each, a valid mesh with every hex
// positive, and the volume Euler characteristic of the solid (ball 1, solid torus 0).
TEST(Tetsplit, BuiltinShapesGiveValidMeshes) {
  const std::pair<const char*, std::int64_t> shapes[] = {
      {"sphere", 1}, {"ellipsoid", 1}, {"torus", 0}, {"box-hole", 0}};
  for (const auto& [name, chi] : shapes) {
    SCOPED_TRACE(name);
    const HexMesh m = tetsplit(builtin_surface(name));
    ASSERT_GT(m.hex_count(), 0u);
    EXPECT_EQ(m.hex_count() % 4, 0u);
    const Topology t = Topology::build(m);
    const ValidationReport r = validate(m, t);
    EXPECT_TRUE(r.valid());
    EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
    EXPECT_EQ(r.euler_volume, chi);
  }
}

TEST(Tetsplit, VolumeBoundRefines) {
  const HexMesh coarse = tetsplit(sphere_surface(1));
  const HexMesh fine = tetsplit(sphere_surface(1), {1.414, 0.005});
  EXPECT_GT(fine.hex_count(), coarse.hex_count());
}

// A bound so small that the tets' hexes could not be numbered is refused before TetGen runs
// (it would have spent hours and all the memory there is); a bound asking for a few tets runs.
TEST(Tetsplit, AVolumeBoundAskingForTooManyTetsIsRefusedAtOnce) {
  const TriangleSurface cube =
      read_surface(testing::write_temp("unit.off",
                                       "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                       "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n"));
  EXPECT_NEAR(largest_enclosed_volume(cube), 1.0, 1e-12);
  EXPECT_NEAR(largest_enclosed_volume(sphere_surface(3)), 4.0 / 3.0 * M_PI, 0.05);
  // Two pieces, the second a cube of side 2 turned inside out (its triangles reversed): each
  // piece counts on its own, so they do not cancel (a whole-surface sum would give 1 - 8).
  TriangleSurface two = cube;
  const auto offset = static_cast<std::uint32_t>(cube.points.size() / 3);
  for (double x : cube.points) two.points.push_back(2 * x + 5);
  for (const auto& t : cube.triangles) two.triangles.push_back({t[0] + offset, t[2] + offset, t[1] + offset});
  EXPECT_NEAR(largest_enclosed_volume(two), 8.0, 1e-12);
  EXPECT_THROW(tetsplit(two, {1.414, 1e-12}), UsageError);
  try {
    tetsplit(cube, {1.414, 1e-12});
    ADD_FAILURE() << "not refused";
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("a volume bound of 1e-12 asks for at least 1e+12 tetrahedra in a solid of volume 1"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("this check passes a bound of at least 2.24e-08"), std::string::npos) << m;
  }
  EXPECT_GT(tetsplit(cube, {1.414, 0.05}).hex_count(), 4 * 20u);  // a bound at 20 tets is kept
  // The bound the message names passes the check however it rounds (printed to 3 digits, it
  // is rounded up): for cubes of several sizes, 4 V / bound <= kMaxHexes.
  for (double side : {0.7656, 0.9, 1.23456, 3.3}) {
    TriangleSurface scaled = cube;
    for (double& x : scaled.points) x *= side;
    try {
      tetsplit(scaled, {1.414, 1e-15});
      ADD_FAILURE() << "not refused";
    } catch (const UsageError& e) {
      const std::string m = e.what();
      const double bound = std::stod(m.substr(m.find("at least ", m.find("this check")) + 9));
      EXPECT_LE(4 * largest_enclosed_volume(scaled) / bound, static_cast<double>(kMaxHexes)) << m;
    }
  }
}

// A radius-edge bound below 1 can be out of reach (TetGen refined the sphere for ever at 0.9):
// refused; 1 itself and 0 (no quality refinement) run.
TEST(Tetsplit, ARadiusEdgeBoundBelowOneIsRefused) {
  EXPECT_THROW(tetsplit(sphere_surface(1), {0.9, 0}), UsageError);
  EXPECT_GT(tetsplit(sphere_surface(1), {1.0, 0}).hex_count(), 0u);
  EXPECT_GT(tetsplit(sphere_surface(1), {0.0, 0}).hex_count(), 0u);
}

TEST(Tetsplit, ReadsAnOffSurface) {
  const auto path = testing::write_temp("cube.off",
                                        "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                        "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n");
  const TriangleSurface s = read_surface(path);
  EXPECT_EQ(s.points.size(), 24u);
  EXPECT_EQ(s.triangles.size(), 12u);
  const HexMesh m = tetsplit(s);
  const Topology t = Topology::build(m);
  EXPECT_TRUE(validate(m, t).valid());
  EXPECT_THROW(read_surface(testing::write_temp("junk.off", "not a surface")), ParseError);
}

TEST(Tetsplit, UnknownShapeIsRefused) { EXPECT_THROW(builtin_surface("teapot"), std::invalid_argument); }

}  // namespace
}  // namespace hexproof
