#include "validators/boundary_checks.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "support/test_meshes.h"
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
using Chis = std::vector<std::int64_t>;

TEST(BoundaryChecks, EulerOfGridAndRingBoundaries) {
  const HexMesh grid = make_grid(3, 2, 2);
  EXPECT_EQ(boundary_euler_characteristics(Topology::build(grid)), Chis{2});
  const HexMesh ring = testing::hex_ring(5);
  EXPECT_EQ(boundary_euler_characteristics(Topology::build(ring)), Chis{0});
  const HexMesh cube = testing::single_hex();
  EXPECT_EQ(boundary_euler_characteristics(Topology::build(cube)), Chis{2});
}

// Two separate cubes: two components, numbered by their smallest face id.
TEST(BoundaryChecks, EulerPerComponent) {
  const HexMesh m = testing::glued(testing::single_hex(), testing::translated(testing::single_hex(), 3, 0, 0), {});
  EXPECT_EQ(boundary_euler_characteristics(Topology::build(m)), (Chis{2, 2}));
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), Names{});
  EXPECT_EQ(r.euler_boundary, (Chis{2, 2}));
  EXPECT_EQ(r.euler_volume, 2);
}

// A grid with a hollow: a 3x3x3 grid without its centre hex has an outer sphere and an inner one.
TEST(BoundaryChecks, EulerOfHollowGrid) {
  HexMesh m = make_grid(3, 3, 3);
  m.hex_vertices.erase(m.hex_vertices.begin() + 8 * 13, m.hex_vertices.begin() + 8 * 14);
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), Names{});
  EXPECT_EQ(r.euler_boundary, (Chis{2, 2}));
  EXPECT_EQ(r.euler_volume, 2);  // a ball with a hole is homotopic to a sphere: 1 - 0 + 1
}

// Two cubes touching at one corner: the boundary faces there form two cycles. The vertex's link
// is two disks and its boundary star two pieces (Mitchell 4), so those fail with it.
TEST(BoundaryChecks, PinchedVertex) {
  const ValidationReport r = validate_mesh(testing::cubes_sharing_vertex());
  EXPECT_EQ(failed_checks(r), (Names{"boundary_vertex_not_one_cycle", "vertex_link_not_sphere_or_disk",
                                     "mitchell_4_boundary_star_is_one_disk"}));
  EXPECT_EQ(check(r, "boundary_vertex_not_one_cycle").examples, Ids{6});
  EXPECT_EQ(r.euler_boundary, (Chis{2, 2}));
}

// Two cubes touching along one edge: that edge lies in four boundary faces and its fan is two
// chains (so its two vertices are joined twice: Mitchell 7), and the links of its ends are two
// disks glued at a point. The pinch check stays quiet: it is only about vertices whose edges
// are all fine.
TEST(BoundaryChecks, EdgeInFourBoundaryFaces) {
  const ValidationReport r = validate_mesh(testing::cubes_sharing_edge());
  EXPECT_EQ(failed_checks(r),
            (Names{"boundary_edge_not_in_two_faces", "vertex_link_not_sphere_or_disk",
                   "mitchell_4_boundary_star_is_one_disk", "mitchell_7_vertex_pair_has_one_edge_fan"}));
  EXPECT_EQ(check(r, "boundary_edge_not_in_two_faces").count, 1u);
  EXPECT_EQ(check(r, "vertex_link_not_sphere_or_disk").examples, (Ids{2, 6}));
}

}  // namespace
}  // namespace hexproof
