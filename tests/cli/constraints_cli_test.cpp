// hexproof constraints as a user meets it: exit codes, the JSON keys scripts rely on,
// features.vtu, messages for bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "cli/run_hexproof.h"

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "generators/grid.h"
#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using CliResult = testing::CliRun;
using testing::run_hexproof;
using testing::slurp;

TEST(ConstraintsCli, GridJsonHasTheFixedKeys) {
  const auto path = testing::write_temp("cons_grid.vtu", "");
  write_mesh(make_grid(3, 2, 2), path);
  const CliResult r = run_hexproof("constraints " + path.string() + " --json -", /*merge_stderr=*/false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);  // nothing but JSON on stdout
  const auto& c = doc["constraints"];
  EXPECT_EQ(c["surfaces"], 6);
  EXPECT_EQ(c["curves"], 12);
  EXPECT_EQ(c["vertices"], 8);
  ASSERT_TRUE(c["surfaces_multi_sheet"].is_array());
  EXPECT_TRUE(c["surfaces_multi_sheet"].empty());
  ASSERT_TRUE(c["sheets"].is_array());
  EXPECT_EQ(c["sheets"].size(), 3u + 2 + 2);
  EXPECT_EQ(c["sheets"][0]["orthogonality_deg"]["min"], 90.0);
  EXPECT_EQ(c["boundary"]["satisfied"], true);
  EXPECT_EQ(doc["mesh"]["hexes"], 12);
  // Same input, same bytes.
  EXPECT_EQ(run_hexproof("constraints " + path.string() + " --json -", false).output, r.output);
}

TEST(ConstraintsCli, AngleOptionAndSummary) {
  const auto path = testing::write_temp("cons_grid2.mesh", "");
  write_mesh(make_grid(2, 2, 2), path);
  const CliResult r = run_hexproof("constraints " + path.string() + " --angle 95");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("features: 1 surfaces, 0 curves, 0 vertices"), std::string::npos) << r.output;
  EXPECT_EQ(run_hexproof("constraints " + path.string() + " --angle 200").exit_code, 2);
}

TEST(ConstraintsCli, OutWritesFeaturesVtu) {
  const auto path = testing::write_temp("cons_grid3.mesh", "");
  write_mesh(make_grid(1, 1, 1), path);
  const auto dir = path.parent_path() / "cons_out";
  std::filesystem::remove_all(dir);
  const CliResult r = run_hexproof("constraints " + path.string() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string vtu = slurp(dir / "features.vtu");
  // 6 quads + 12 curves + 8 vertices.
  EXPECT_NE(vtu.find("NumberOfPoints=\"8\" NumberOfCells=\"26\""), std::string::npos) << vtu.substr(0, 300);
  for (const char* name : {"\"surface\"", "\"curve\"", "\"vertex\"", "\"kind\"", "\"capturing_sheet\""}) {
    EXPECT_NE(vtu.find(name), std::string::npos) << name;
  }
}

// A Medit cube whose Edges section tags its four vertical edges: the tags replace the angle
// test (four one-edge curves, the walls joined over top and bottom into one surface) unless
// --no-tags asks for angles (the box's 6 surfaces).
TEST(ConstraintsCli, MeditTagsReplaceAnglesUnlessNoTags) {
  const auto path = testing::write_temp("cons_tagged.mesh",
                                        "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n"
                                        "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
                                        "Edges\n4\n1 5 1\n2 6 1\n3 7 1\n4 8 1\n"
                                        "Hexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n");
  const CliResult tagged = run_hexproof("constraints " + path.string() + " --json -", false);
  ASSERT_EQ(tagged.exit_code, 0) << tagged.output;
  const auto t = nlohmann::json::parse(tagged.output)["constraints"];
  EXPECT_EQ(t["feature_source"], "tags");
  EXPECT_EQ(t["curves"], 4);
  EXPECT_EQ(t["surfaces"], 1);
  EXPECT_EQ(t["tags"]["edges_not_on_boundary"], 0);
  const CliResult angles = run_hexproof("constraints " + path.string() + " --no-tags --json -", false);
  ASSERT_EQ(angles.exit_code, 0) << angles.output;
  const auto a = nlohmann::json::parse(angles.output)["constraints"];
  EXPECT_EQ(a["feature_source"], "dihedral");
  EXPECT_EQ(a["surfaces"], 6);
  EXPECT_EQ(a["curves"], 12);
}

TEST(ConstraintsCli, BadFileIsTwoWithMessage) {
  const auto path = testing::write_temp("cons_bad.mesh",
                                        "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 0 0\n"
                                        "Hexahedra\n1\n1 2 3 4 5 6 7 9 0\nEnd\n");
  const CliResult r = run_hexproof("constraints " + path.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(path.string() + ":8"), std::string::npos) << r.output;
  EXPECT_EQ(run_hexproof("constraints /nonexistent/none.mesh").exit_code, 2);
  EXPECT_EQ(run_hexproof("constraints").exit_code, 2);
}

TEST(ConstraintsCli, NonAnalysableMeshIsThreeWithReason) {
  const auto path = testing::write_temp("cons_nonmanifold.mesh", "");
  write_mesh(testing::cubes_sharing_edge(), path);
  const CliResult r = run_hexproof("constraints " + path.string() + " --json -", false);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  EXPECT_EQ(doc["analysis"]["done"], false);
  EXPECT_TRUE(doc["analysis"]["reason"].is_string());
  EXPECT_FALSE(doc.contains("constraints"));
}

}  // namespace
}  // namespace hexproof
