// read_surface names the file (and the line) in its errors, and tells an unreadable file (ParseError)
// from a readable surface that cut, octree and tetsplit cannot take because it is open
// (InputError).
#include "generators/surface_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "reference/mesh/errors.h"
#include "support/test_meshes.h"

namespace hexproof::generators {
namespace {

TEST(SurfaceReader, AnUnreadableFileIsAParseErrorNamingItAndTheLine) {
  const auto path = testing::write_temp("garbage.off", "this is not OFF\n");
  try {
    read_surface(path);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.path(), path.string());
    EXPECT_EQ(e.where(), ParseError::Where::kLine);
    EXPECT_EQ(e.position(), 1u);
  }
  // A format hexproof does not read itself goes to CGAL, whose failure names the file alone.
  const auto ply = testing::write_temp("garbage.ply", "this is not PLY\n");
  try {
    read_surface(ply);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where(), ParseError::Where::kFile);
    EXPECT_NE(std::string(e.what()).find("by CGAL, which could not read this one"), std::string::npos) << e.what();
  }
}

std::string input_error_of(const std::filesystem::path& path) {
  try {
    read_surface(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was read";
  return {};
}

// Not closed: the message names the first polygon (in file order) with an open edge, by line,
// and the edge by its points.
TEST(SurfaceReader, AnOpenSurfaceIsAnInputErrorNamingThePolygonAndTheEdge) {
  const auto one = testing::write_temp("one_triangle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(input_error_of(one), one.string() +
                                     ":6: the surface is not closed: 3 edges lie on one polygon only, for example "
                                     "the edge from (0, 0, 0) to (1, 0, 0) of polygon 1");
  // The tetrahedron without its fourth triangle: the three edges around the hole are open, and
  // the first polygon holding one is the first triangle (line 5).
  const auto holed = testing::write_temp("holed.obj",
                                         "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                         "f 1 3 2\nf 1 2 4\nf 2 3 4\n");
  EXPECT_EQ(input_error_of(holed), holed.string() +
                                       ":5: the surface is not closed: 3 edges lie on one polygon only, for example "
                                       "the edge from (0, 0, 0) to (0, 1, 0) of polygon 1");
}

// Two more triangles on an edge of a closed tetrahedron: that edge lies on four polygons.
TEST(SurfaceReader, AnEdgeOnThreePolygonsIsRefusedByLine) {
  const auto fin = testing::write_temp("fin.off",
                                       "OFF\n6 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 -1 0\n2 2 2\n"
                                       "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 1 4\n3 0 4 1\n");
  EXPECT_EQ(input_error_of(fin), fin.string() +
                                     ":9: the surface is not a closed manifold: 1 edge lies on three or more "
                                     "polygons, the edge from (1, 0, 0) to (0, 0, 0) of polygon 1");
}

// A closed tetrahedron reads back with its 4 points and 4 triangles.
TEST(SurfaceReader, AClosedSurfaceReads) {
  const auto path =
      testing::write_temp("tet.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const TriangleSurface s = read_surface(path);
  EXPECT_EQ(s.points.size(), 12u);
  EXPECT_EQ(s.triangles.size(), 4u);
}

}  // namespace
}  // namespace hexproof::generators
