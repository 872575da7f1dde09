// Unstitched seams on the command line: refused by default with the seam named and --unglue
// suggested (text and JSON), analysed after --unglue splits it (analyze, validate, constraints,
// convert), with what was split reported.
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/run_hexproof.h"
#include "generators/slit.h"
#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::CliRun;
using testing::run_hexproof;

std::string second_line(const std::string& text) {
  std::istringstream in(text);
  std::string l;
  std::getline(in, l);
  std::getline(in, l);
  return l;
}

// 4 x 4 x 2 grid slit at x = 2 up to y = 2 with its mouth glued: 2 seam edges, 3 seam vertices
// (ids 2, 27, 52 = (2, 0, z)); unglued, 81 vertices and a valid mesh.
std::filesystem::path slit_mesh() {
  const auto path = testing::write_temp("unglue_cli_slit.mesh", "");
  write_mesh(make_slit_grid(4, 4, 2, 2, 2), path);
  return path;
}

TEST(UnglueCli, RefusalNamesTheSeamAndTheOption) {
  const auto path = slit_mesh();
  const std::string expected =
      "unstitched seam: 2 edges where hexes meet only along the edge (2-27, 27-52); 3 vertices whose hexes form 2 "
      "separate fans (2, 27, 52); re-run with --unglue to split them";
  const CliRun text = run_hexproof("analyze " + path.string(), false);
  EXPECT_EQ(text.exit_code, cli::kExitRefused) << text.output;
  EXPECT_EQ(second_line(text.output), "analysis: refused (exit 3): " + expected);
  const CliRun json = run_hexproof("analyze " + path.string() + " --json -", false);
  const auto doc = nlohmann::json::parse(json.output);
  EXPECT_EQ(doc["analysis"]["reason"], expected);
  EXPECT_EQ(doc["analysis"]["seams"]["edges"], 2);
  EXPECT_EQ(doc["analysis"]["seams"]["vertex_list"], nlohmann::json::parse("[2, 27, 52]"));
  EXPECT_EQ(doc["analysis"]["seams"]["edge_list"], nlohmann::json::parse("[[2, 27], [27, 52]]"));
  const CliRun constraints = run_hexproof("constraints " + path.string(), false);
  EXPECT_EQ(constraints.exit_code, cli::kExitRefused);
  EXPECT_EQ(second_line(constraints.output), "analysis: refused (exit 3): " + expected);
  const CliRun validate = run_hexproof("validate " + path.string(), false);
  EXPECT_EQ(validate.exit_code, cli::kExitInvalid);
  EXPECT_EQ(second_line(validate.output), "seams: " + expected.substr(std::string("unstitched seam: ").size()));
}

TEST(UnglueCli, UnglueSplitsReportsAndGoesOn) {
  const auto path = slit_mesh();
  const CliRun analyze = run_hexproof("analyze --unglue " + path.string());
  EXPECT_EQ(analyze.exit_code, cli::kExitSuccess) << analyze.output;
  EXPECT_NE(analyze.output.find("--unglue split 3 vertices whose hexes form separate fans (2, 27, 52) into 3 new "
                                "vertices, numbered from 78"),
            std::string::npos)
      << analyze.output;
  const auto doc = nlohmann::json::parse(run_hexproof("analyze --unglue --json - " + path.string(), false).output);
  EXPECT_EQ(doc["analysis"]["done"], true);
  EXPECT_EQ(doc["mesh"]["vertices"], 81);
  EXPECT_EQ(doc["unglued"]["split_vertices"], 3);
  EXPECT_EQ(doc["unglued"]["list"][1], nlohmann::json::parse(R"({"vertex": 27, "copies": [79]})"));
  EXPECT_EQ(doc["base_complex"]["components"], 4);
  for (const char* cmd : {"validate", "constraints"}) {
    const CliRun r = run_hexproof(std::string(cmd) + " --unglue " + path.string());
    EXPECT_EQ(r.exit_code, cli::kExitSuccess) << cmd << "\n" << r.output;
  }
  const auto out = testing::write_temp("unglue_cli_out.vtu", "");
  const CliRun convert = run_hexproof("convert --unglue " + path.string() + " " + out.string());
  EXPECT_EQ(convert.exit_code, cli::kExitSuccess) << convert.output;
  EXPECT_NE(convert.output.find("(81 vertices, 32 hexes)"), std::string::npos) << convert.output;
  EXPECT_EQ(run_hexproof("analyze " + out.string()).exit_code, cli::kExitSuccess);
}

TEST(UnglueCli, NothingToSplitIsSaidAndChangesNothing) {
  const auto path = testing::write_temp("unglue_cli_cube.mesh", "");
  write_mesh(testing::single_hex(), path);
  const CliRun r = run_hexproof("validate --unglue " + path.string());
  EXPECT_EQ(r.exit_code, cli::kExitSuccess);
  EXPECT_NE(r.output.find("--unglue found no unstitched seam, nothing split"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexproof
