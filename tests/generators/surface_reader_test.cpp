// read_surface names the file in both of its errors, and tells an unreadable file (ParseError)
// from a readable surface that cut, octree and tetsplit cannot take because it is open
// (InputError).
#include "generators/surface_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "reference/mesh/errors.h"
#include "support/test_meshes.h"

namespace hexproof::generators {
namespace {

TEST(SurfaceReader, AnUnreadableFileIsAParseErrorNamingIt) {
  const auto path = testing::write_temp("garbage.off", "this is not OFF\n");
  try {
    read_surface(path);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.path(), path.string());
    EXPECT_EQ(e.where(), ParseError::Where::kFile);
  }
}

TEST(SurfaceReader, AnOpenSurfaceIsAnInputErrorNamingTheFile) {
  const auto path = testing::write_temp("one_triangle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  try {
    read_surface(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("not closed"), std::string::npos) << what;
  }
}

// A closed tetrahedron reads back with its 4 points and 4 triangles.
TEST(SurfaceReader, AClosedSurfaceReads) {
  const auto path = testing::write_temp(
      "tet.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const TriangleSurface s = read_surface(path);
  EXPECT_EQ(s.points.size(), 12u);
  EXPECT_EQ(s.triangles.size(), 4u);
}

}  // namespace
}  // namespace hexproof::generators
