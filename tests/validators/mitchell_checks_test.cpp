#include "validators/mitchell_checks.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "support/test_meshes.h"
#include "validators/boundary_checks.h"
#include "validators/report_helpers.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::check;
using testing::failed_checks;
using testing::validate_mesh;
using Names = std::set<std::string>;
using Ids = std::vector<std::uint64_t>;

HexMesh cube_with(std::initializer_list<std::pair<int, int>> same) {
  HexMesh m = testing::single_hex();
  for (auto [corner, as] : same) m.hex_vertices[corner] = m.hex_vertices[as];
  return m;
}

TEST(MitchellChecks, AllSevenArePresentAndPassOnGridAndRing) {
  for (const HexMesh& m : {make_grid(2, 3, 2), testing::hex_ring(4)}) {
    const ValidationReport r = validate_mesh(m, false);
    int mitchell = 0;
    for (const CheckResult& c : r.checks) {
      if (c.name.rfind("mitchell_", 0) == 0) {
        ++mitchell;
        EXPECT_EQ(c.count, 0u) << c.name;
      }
    }
    EXPECT_EQ(mitchell, 7);
  }
}

// 1: corner 1 collapsed onto corner 0, so local edge {0,1} joins vertex 0 to itself.
TEST(MitchellChecks, Condition1EdgeWithOneVertex) {
  const ValidationReport r = validate_mesh(cube_with({{1, 0}}), false);
  EXPECT_EQ(failed_checks(r), (Names{"hex_repeated_vertex", "mitchell_1_edge_has_two_distinct_vertices"}));
  EXPECT_EQ(check(r, "mitchell_1_edge_has_two_distinct_vertices").count, 1u);
}

// 2: a stray vertex. A warning, like unreferenced_vertex: a point in no hex is not part of the
// cell complex whose dual Mitchell describes.
TEST(MitchellChecks, Condition2StrayVertexIsAWarning) {
  HexMesh m = make_grid(1, 1, 2);
  m.add_vertex(9, 9, 9);
  const ValidationReport r = validate_mesh(m);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(check(r, "mitchell_2_every_vertex_in_a_hex").examples, Ids{12});
  EXPECT_EQ(check(r, "mitchell_2_every_vertex_in_a_hex").severity, Severity::kWarning);
}

// 3 and 6: corner 3 is corner 1 again and corner 7 is corner 5, which makes the x- face
// {0,4,7,3} and the y- face {0,1,5,4} the same face, run through in opposite directions, and
// likewise x+ and y+: two faces whose two half-faces belong to one hex (a chord segment from a
// centroid back to itself) and a hex with four distinct faces. The bottom and top faces lose
// two edges each (Mitchell 5). Corners 0, 2, 4, 6 keep a single corner, but two of their three
// edges coincide, so their links are degenerate and the fans of those doubled edges cannot be
// ordered (Mitchell 7, boundary edges in four boundary faces). The edge 1-5 between the two
// folded faces is off the boundary in two slots of the one hex (interior_edge_of_valence_2).
TEST(MitchellChecks, Conditions3And6FaceTwiceInOneHex) {
  const ValidationReport r = validate_mesh(cube_with({{3, 1}, {7, 5}}), false);
  EXPECT_EQ(failed_checks(r), (Names{"hex_repeated_vertex", "mitchell_3_interior_face_in_two_distinct_hexes",
                                     "mitchell_5_face_has_four_distinct_edges", "mitchell_6_hex_has_six_distinct_faces",
                                     "mitchell_7_vertex_pair_has_one_edge_fan", "boundary_edge_not_in_two_faces",
                                     "vertex_link_not_sphere_or_disk", "interior_edge_of_valence_2"}));
  EXPECT_EQ(check(r, "mitchell_3_interior_face_in_two_distinct_hexes").count, 2u);
  EXPECT_EQ(check(r, "mitchell_6_hex_has_six_distinct_faces").examples, Ids{0});
  EXPECT_EQ(check(r, "mitchell_5_face_has_four_distinct_edges").count, 2u);
}

// 4: a pinched boundary vertex.
TEST(MitchellChecks, Condition4PinchedVertex) {
  const ValidationReport r = validate_mesh(testing::cubes_sharing_vertex());
  EXPECT_EQ(check(r, "mitchell_4_boundary_star_is_one_disk").examples, Ids{6});
}

// 5: corner 2 collapsed onto corner 0 (a diagonal of the bottom face): that face runs 0,3,0,1
// and has only two distinct edges. Its edges {0,1} and {0,3} are then each in three boundary
// faces. Corners 1 and 3 see two of their edges coincide: their links are degenerate, and the
// two side faces at each of them share two edges (a boundary face doublet).
TEST(MitchellChecks, Condition5FaceWithTwoEdges) {
  const ValidationReport r = validate_mesh(cube_with({{2, 0}}), false);
  EXPECT_EQ(failed_checks(r),
            (Names{"hex_repeated_vertex", "mitchell_5_face_has_four_distinct_edges", "boundary_edge_not_in_two_faces",
                   "boundary_face_doublet", "vertex_link_not_sphere_or_disk", "mitchell_4_boundary_star_is_one_disk"}));
  EXPECT_EQ(check(r, "mitchell_5_face_has_four_distinct_edges").count, 1u);
  EXPECT_EQ(check(r, "vertex_link_not_sphere_or_disk").examples, (Ids{1, 3}));
}

// 7: two 2x2x3 grids sharing their interior edge (1,1,1)-(1,1,2): the hexes around that vertex
// pair form two closed fans, i.e. the two vertices are joined by two edges. The links of the
// two ends are two spheres touching at a point.
TEST(MitchellChecks, Condition7TwoFansOnOneVertexPair) {
  const std::uint32_t lower = 1 + 3 * (1 + 3 * 1), upper = 1 + 3 * (1 + 3 * 2);
  const HexMesh m = testing::glued(make_grid(2, 2, 3), make_grid(2, 2, 3), {{lower, lower}, {upper, upper}});
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), (Names{"mitchell_7_vertex_pair_has_one_edge_fan", "vertex_link_not_sphere_or_disk"}));
  EXPECT_EQ(check(r, "mitchell_7_vertex_pair_has_one_edge_fan").count, 1u);
  EXPECT_EQ(check(r, "vertex_link_not_sphere_or_disk").examples, (Ids{lower, upper}));
}

// Without repeated vertices the short path (conditions 1, 5 and 6 skipped, 3 from the overused
// faces) gives the same results as the full passes, also on non-manifold meshes.
TEST(MitchellChecks, ShortPathWithoutRepeatedVerticesAgrees) {
  std::size_t failures = 0;
  for (const HexMesh& m : {make_grid(2, 3, 2), testing::three_hexes_on_one_face(), testing::cubes_sharing_edge(),
                           testing::cubes_sharing_vertex(), testing::doublet()}) {
    const Topology t = Topology::build(m);
    ValidationReport full, short_path;
    add_mitchell_checks(t, boundary_star_flags(m, t), full, /*repeated_vertices=*/true);
    add_mitchell_checks(t, boundary_star_flags(m, t), short_path, /*repeated_vertices=*/false);
    ASSERT_EQ(full.checks.size(), short_path.checks.size());
    for (std::size_t i = 0; i < full.checks.size(); ++i) {
      EXPECT_EQ(full.checks[i].name, short_path.checks[i].name);
      EXPECT_EQ(full.checks[i].count, short_path.checks[i].count) << full.checks[i].name;
      EXPECT_EQ(full.checks[i].examples, short_path.checks[i].examples) << full.checks[i].name;
      failures += full.checks[i].count;
    }
  }
  EXPECT_GT(failures, 0u);  // the defects are there (condition 3 among them)
}

}  // namespace
}  // namespace hexproof
