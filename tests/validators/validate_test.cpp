#include "validators/validate.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "generators/grid.h"
#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"
#include "validators/report_helpers.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::failed_checks;
using testing::validate_mesh;
using Names = std::set<std::string>;

// The names and order scripts see. Changing one is an interface change.
const std::vector<std::string> kAllChecks{
    "hex_repeated_vertex",
    "face_shared_by_more_than_two_hexes",
    "hex_doublet",
    "interior_face_doublet",
    "boundary_face_doublet",
    "vertex_link_not_sphere_or_disk",
    "inconsistent_orientation",
    "unreferenced_vertex",
    "boundary_edge_not_in_two_faces",
    "boundary_vertex_not_one_cycle",
    "mitchell_1_edge_has_two_distinct_vertices",
    "mitchell_2_every_vertex_in_a_hex",
    "mitchell_3_interior_face_in_two_distinct_hexes",
    "mitchell_4_boundary_star_is_one_disk",
    "mitchell_5_face_has_four_distinct_edges",
    "mitchell_6_hex_has_six_distinct_faces",
    "mitchell_7_vertex_pair_has_one_edge_fan",
    "interior_edge_of_valence_2",
    "non_finite_coordinate",
    "inverted_hex",
    "degenerate_hex",
    "coincident_vertices",
    "hex_at_coincident_vertices",
};

std::vector<std::string> names(const ValidationReport& r) {
  std::vector<std::string> out;
  for (const CheckResult& c : r.checks) out.push_back(c.name);
  return out;
}

TEST(Validate, GridPassesEveryCheck) {
  const HexMesh m = make_grid(4, 3, 2);
  const ValidationReport r = validate_mesh(m);
  EXPECT_EQ(names(r), kAllChecks);
  for (const CheckResult& c : r.checks) EXPECT_EQ(c.count, 0u) << c.name;
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.vertices, 60u);
  EXPECT_EQ(r.hexes, 24u);
  EXPECT_EQ(r.euler_volume, 1);
  EXPECT_EQ(r.euler_boundary, std::vector<std::int64_t>{2});
}

TEST(Validate, RingPassesEveryCheck) {
  const ValidationReport r = validate_mesh(testing::hex_ring(6));
  for (const CheckResult& c : r.checks) EXPECT_EQ(c.count, 0u) << c.name;
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.euler_volume, 0);
  EXPECT_EQ(r.euler_boundary, std::vector<std::int64_t>{0});
}

TEST(Validate, WithoutGeometry) {
  const ValidationReport r = validate_mesh(make_grid(2, 2, 2), false);
  EXPECT_EQ(names(r), std::vector<std::string>(kAllChecks.begin(), kAllChecks.end() - 5));  // no geometric or cause checks
  EXPECT_FALSE(r.quality.computed);
  EXPECT_NE(format_summary(r).find("quality: not computed"), std::string::npos);
}

TEST(Validate, EmptyMesh) {
  const ValidationReport r = validate_mesh(HexMesh{});
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.euler_volume, 0);
  EXPECT_TRUE(r.euler_boundary.empty());
  EXPECT_EQ(r.quality.measured_hexes, 0u);
}

TEST(Validate, DeterministicOutput) {
  const HexMesh m = testing::cubes_sharing_edge();
  EXPECT_EQ(to_json(validate_mesh(m)).dump(), to_json(validate_mesh(m)).dump());
}

TEST(Validate, SummaryOfAValidMesh) {
  const std::string s = format_summary(validate_mesh(make_grid(2, 1, 1)));
  EXPECT_NE(s.find("mesh: 2 hexes, 12 vertices"), std::string::npos) << s;
  EXPECT_NE(s.find("result: VALID (23 checks, 0 failed, 0 warnings)"), std::string::npos) << s;
  EXPECT_NE(s.find("euler: volume 1; 1 boundary component: 2"), std::string::npos) << s;
  EXPECT_NE(s.find("scaled Jacobian min 1 mean 1 max 1"), std::string::npos) << s;
  EXPECT_NE(s.find("[0.9, 1]"), std::string::npos) << s;
  EXPECT_EQ(s.back(), '\n');
}

TEST(Validate, SummaryNamesFailedChecksAndWarnings) {
  HexMesh m = testing::cubes_sharing_vertex();
  m.add_vertex(7, 7, 7);
  const std::string s = format_summary(validate_mesh(m));
  EXPECT_NE(s.find("result: INVALID"), std::string::npos) << s;
  EXPECT_NE(s.find("  boundary_vertex_not_one_cycle: 1 vertex, first 6\n"), std::string::npos) << s;
  EXPECT_NE(s.find("warnings:\n  unreferenced_vertex: 1 vertex, first 15\n"), std::string::npos) << s;
}

// The shared corpus, when present: real meshes from published methods, read with hexproof's
// readers. Every failing check is one documented in docs/definitions.md ("Shared corpus"); the
// defects there were confirmed with an independent script. On a valid mesh the boundary's Euler
// characteristic is twice the volume's (a compact 3-manifold with boundary).
TEST(Validate, SharedCorpusMeshesHaveOnlyDocumentedErrors) {
  if (!testing::shared_corpus_present()) GTEST_SKIP() << "shared corpus not present";
  struct Expected {
    std::string file;
    Names failed;
    std::int64_t euler_volume;
  };
  const std::vector<Expected> cases{
      {"2023_Zoccheddu_HexBox/CAD2.mesh", {}, 1},
      {"2023_Zoccheddu_HexBox/CAD9.mesh", {}, 0},
      {"2023_Zoccheddu_HexBox/Hollow-sphere.mesh", {}, 2},
      {"2024_Tong_HybridOctreeHex/glass2.vtk", {}, 1},
      {"OpenVolumeMesh_testdata/Cylinder.ovm", {}, 1},
      // 48 hexes in 24 doublets, each exactly flat at the doubled edge.
      {"2023_Zoccheddu_HexBox/CAD10.mesh", {"hex_doublet", "interior_face_doublet", "degenerate_hex", "interior_edge_of_valence_2"}, -1},
      // Two boundary edges each in four boundary faces (812-815, 822-824), and 11 inverted hexes.
      {"2022_Yu_HexDom/fertility3_hex.vtk",
       {"boundary_face_doublet", "vertex_link_not_sphere_or_disk", "boundary_edge_not_in_two_faces",
        "mitchell_4_boundary_star_is_one_disk", "mitchell_7_vertex_pair_has_one_edge_fan", "inverted_hex"},
       -3},
  };
  for (const Expected& e : cases) {
    const ReadResult read = read_mesh(testing::shared_corpus() / e.file);
    const Topology topo = Topology::build(read.mesh);
    const ValidationReport r = validate(read.mesh, topo);
    EXPECT_EQ(failed_checks(r), e.failed) << e.file << "\n" << format_summary(r);
    EXPECT_EQ(r.euler_volume, e.euler_volume) << e.file;
    if (e.failed.empty()) {
      std::int64_t boundary = 0;
      for (std::int64_t chi : r.euler_boundary) boundary += chi;
      EXPECT_EQ(boundary, 2 * r.euler_volume) << e.file;
    }
  }
  const ValidationReport fertility = [] {
    const ReadResult read = read_mesh(testing::shared_corpus() / "2022_Yu_HexDom/fertility3_hex.vtk");
    return validate(read.mesh, Topology::build(read.mesh));
  }();
  EXPECT_EQ(testing::check(fertility, "boundary_edge_not_in_two_faces").count, 2u);
  EXPECT_EQ(fertility.quality.inverted, 11u);
}

}  // namespace
}  // namespace hexproof
