#include "validators/combinatorial_checks.h"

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
using testing::LinkTriangle;
using testing::validate_mesh;
using Names = std::set<std::string>;
using Ids = std::vector<std::uint64_t>;

constexpr std::uint32_t kZ1 = 100, kZ2 = 101;  // labels for two link edges with the same ends

// A disk whose boundary is two link edges z1, z2 joining the same link vertices a=0, b=1, with
// interior link vertices c=2, d=3: the link of a boundary vertex with exactly two boundary faces.
std::vector<LinkTriangle> two_gon_disk() {
  return {{{0, 1, 2}, {kZ1, LinkTriangle::kByEnds, LinkTriangle::kByEnds}},
          {{0, 2, 3}},
          {{1, 3, 2}},
          {{0, 3, 1}, {LinkTriangle::kByEnds, LinkTriangle::kByEnds, kZ2}}};
}

// Two such disks glued along z1 and z2 (the second mirrored, with c'=4, d'=5): a sphere in which
// z1 and z2 are interior link edges with the same ends.
std::vector<LinkTriangle> two_gon_sphere() {
  auto link = two_gon_disk();
  link.push_back({{0, 4, 1}, {LinkTriangle::kByEnds, LinkTriangle::kByEnds, kZ1}});
  link.push_back({{0, 5, 4}});
  link.push_back({{1, 4, 5}});
  link.push_back({{0, 1, 5}, {kZ2, LinkTriangle::kByEnds, LinkTriangle::kByEnds}});
  return link;
}

TEST(CombinatorialChecks, GridAndRingPass) {
  for (const HexMesh& m : {make_grid(3, 2, 2), testing::hex_ring(6)}) {
    const ValidationReport r = validate_mesh(m);
    EXPECT_EQ(failed_checks(r), Names{});
    EXPECT_EQ(testing::warnings(r), Names{});
  }
}

// The star of an interior grid vertex built from its octahedral link: a control for the
// link-built meshes below, which would otherwise test the builder as much as the checks.
TEST(CombinatorialChecks, OctahedronStarPasses) {
  const ValidationReport r = validate_mesh(testing::star_from_link(testing::octahedron_link()), false);
  EXPECT_EQ(failed_checks(r), Names{});
}

// Corner 6 is corner 0 again: body-diagonal corners have no face or edge in common, so every
// face still has 4 distinct vertices and only the repeated vertex itself is reported (the
// vertex-local checks skip vertices of such a hex; see docs/definitions.md).
TEST(CombinatorialChecks, RepeatedVertexOnBodyDiagonal) {
  HexMesh m = testing::single_hex();
  m.hex_vertices[6] = m.hex_vertices[0];
  const ValidationReport r = validate_mesh(m, false);
  EXPECT_EQ(failed_checks(r), Names{"hex_repeated_vertex"});
  EXPECT_EQ(check(r, "hex_repeated_vertex").examples, Ids{0});
  // The dropped vertex 6 is now a stray point.
  EXPECT_EQ(testing::warnings(r), (Names{"unreferenced_vertex", "mitchell_2_every_vertex_in_a_hex"}));
}

// Three hexes on one face. The face is also the dual of a chord segment with three centroids
// (Mitchell 3), its edges' fans cannot be ordered (Mitchell 7), its edges have three boundary
// faces, and the link of each of its vertices has a link edge in three triangles.
TEST(CombinatorialChecks, FaceOnThreeHexes) {
  const ValidationReport r = validate_mesh(testing::three_hexes_on_one_face());
  EXPECT_EQ(failed_checks(r),
            (Names{"face_shared_by_more_than_two_hexes", "mitchell_3_interior_face_in_two_distinct_hexes",
                   "mitchell_7_vertex_pair_has_one_edge_fan", "boundary_edge_not_in_two_faces",
                   "vertex_link_not_sphere_or_disk", "mitchell_4_boundary_star_is_one_disk"}));
  EXPECT_EQ(check(r, "face_shared_by_more_than_two_hexes").count, 1u);
  EXPECT_EQ(check(r, "vertex_link_not_sphere_or_disk").examples, (Ids{0, 1, 2, 3}));
}

// testing::doublet(): two hexes glued along two faces. At the ends of the valence-2 edge the
// two bottom (top) boundary faces share two edges, so a boundary face doublet comes with it.
TEST(CombinatorialChecks, HexDoublet) {
  const HexMesh m = testing::doublet();
  const ValidationReport r = validate_mesh(m, false);
  EXPECT_EQ(failed_checks(r), (Names{"hex_doublet", "boundary_face_doublet", "interior_edge_of_valence_2"}));
  EXPECT_EQ(check(r, "hex_doublet").examples, (Ids{0, 1}));
  EXPECT_EQ(check(r, "boundary_face_doublet").count, 4u);  // two pairs: bottom and top faces
}

// Four hexes around a boundary vertex whose link is a disk bounded by two link edges with the
// same ends: exactly two boundary faces at the vertex, sharing both their edges there. No two
// hexes share two faces.
TEST(CombinatorialChecks, BoundaryFaceDoubletAlone) {
  const HexMesh m = testing::star_from_link(two_gon_disk());
  const ValidationReport r = validate_mesh(m, false);
  EXPECT_EQ(failed_checks(r), Names{"boundary_face_doublet"});
  EXPECT_EQ(check(r, "boundary_face_doublet").count, 2u);
}

// The same two link edges inside a sphere: two interior faces sharing two edges.
TEST(CombinatorialChecks, InteriorFaceDoubletAlone) {
  const HexMesh m = testing::star_from_link(two_gon_sphere());
  const ValidationReport r = validate_mesh(m, false);
  EXPECT_EQ(failed_checks(r), Names{"interior_face_doublet"});
  EXPECT_EQ(check(r, "interior_face_doublet").count, 2u);
}

// An interior vertex whose link is a torus (14 hexes around it): connected, every link edge in
// two triangles, every fan fine, but Euler characteristic 0.
TEST(CombinatorialChecks, TorusLink) {
  const ValidationReport r = validate_mesh(testing::star_from_link(testing::torus_link()), false);
  EXPECT_EQ(failed_checks(r), Names{"vertex_link_not_sphere_or_disk"});
  EXPECT_EQ(check(r, "vertex_link_not_sphere_or_disk").examples, Ids{0});
}

// Two 2x2x2 grids sharing only their centre vertex: interior there, with a link of two spheres.
// Each hex is straight and positive (the blocks overlap in space, which is not checked).
TEST(CombinatorialChecks, LinkOfTwoSpheres) {
  const std::uint32_t centre = 1 + 3 * (1 + 3 * 1);
  const HexMesh m = testing::glued(make_grid(2, 2, 2), make_grid(2, 2, 2), {{centre, centre}});
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(failed_checks(r), Names{"vertex_link_not_sphere_or_disk"});
  EXPECT_EQ(check(r, "vertex_link_not_sphere_or_disk").examples, Ids{centre});
  EXPECT_EQ(r.euler_volume, 1);  // 53 - 108 + 72 - 16
  EXPECT_EQ(r.euler_boundary, (std::vector<std::int64_t>{2, 2}));
}

// Hex 1 of a 2x1x1 grid listed mirrored (x flipped): the shared face is run through in the same
// cyclic order by both hexes. Geometrically hex 1 is then inverted.
TEST(CombinatorialChecks, InconsistentOrientation) {
  HexMesh m = make_grid(2, 1, 1);
  auto h = m.hex(HexId(1));
  const std::array<std::uint32_t, 8> mirrored{h[1], h[0], h[3], h[2], h[5], h[4], h[7], h[6]};
  std::copy(mirrored.begin(), mirrored.end(), m.hex_vertices.begin() + 8);
  const ValidationReport r = validate_mesh(m, false);
  EXPECT_EQ(failed_checks(r), Names{"inconsistent_orientation"});
  EXPECT_EQ(check(r, "inconsistent_orientation").count, 1u);
  EXPECT_EQ(failed_checks(validate_mesh(m)), (Names{"inconsistent_orientation", "inverted_hex"}));
}

TEST(CombinatorialChecks, UnreferencedVertexIsOnlyAWarning) {
  HexMesh m = testing::single_hex();
  m.add_vertex(5, 5, 5);
  const ValidationReport r = validate_mesh(m);
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(failed_checks(r), Names{});
  EXPECT_EQ(testing::warnings(r), (Names{"unreferenced_vertex", "mitchell_2_every_vertex_in_a_hex"}));
  EXPECT_EQ(check(r, "unreferenced_vertex").examples, Ids{8});
  EXPECT_EQ(check(r, "unreferenced_vertex").severity, Severity::kWarning);
  EXPECT_EQ(r.euler_volume, 1);  // the stray vertex is not counted
}

TEST(CombinatorialChecks, VolumeEulerCharacteristic) {
  const HexMesh grid = make_grid(3, 2, 4);
  EXPECT_EQ(volume_euler_characteristic(Topology::build(grid)), 1);
  const HexMesh ring = testing::hex_ring(7);
  EXPECT_EQ(volume_euler_characteristic(Topology::build(ring)), 0);
  const HexMesh two = testing::cubes_sharing_vertex();
  EXPECT_EQ(volume_euler_characteristic(Topology::build(two)), 1);  // 15 - 24 + 12 - 2
}

// Examples are the smallest offending ids in increasing order, at most kMaxExamples of them,
// and the count is complete.
TEST(CombinatorialChecks, ExamplesAreSmallestIdsInOrder) {
  HexMesh m = make_grid(4, 4, 1);
  for (std::uint32_t h = 0; h < 16; ++h) m.hex_vertices[8 * h + 6] = m.hex_vertices[8 * h + 0];
  const ValidationReport r = validate_mesh(m, false);
  const CheckResult& c = check(r, "hex_repeated_vertex");
  EXPECT_EQ(c.count, 16u);
  EXPECT_EQ(c.examples, (Ids{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

}  // namespace
}  // namespace hexproof
