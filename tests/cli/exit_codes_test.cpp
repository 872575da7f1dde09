// Exit codes (cli/exit_codes.h): 1 analysed (or validated) and invalid, 2 unreadable or bad
// usage, 3 read but the structure cannot be analysed, with the reason in the text's first lines.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/run_hexproof.h"
#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

using testing::CliRun;
using testing::run_hexproof;

// Line k (from 0) of the text, "" past its end.
std::string line(const std::string& text, int k) {
  std::istringstream in(text);
  std::string l;
  for (int i = 0; i <= k; ++i) {
    if (!std::getline(in, l)) return "";
  }
  return l;
}

// Two cubes sharing only an edge: readable, validated as invalid, refused by the structure.
TEST(ExitCodes, NonManifoldMeshIsRefusedWithThreeAndTheReasonFirst) {
  const auto path = testing::write_temp("exit_codes_edge.mesh", "");
  write_mesh(testing::cubes_sharing_edge(), path);
  const CliRun analyze = run_hexproof("analyze " + path.string(), false);
  EXPECT_EQ(analyze.exit_code, cli::kExitRefused) << analyze.output;
  EXPECT_EQ(line(analyze.output, 0), "file: " + path.string());
  EXPECT_EQ(line(analyze.output, 1).rfind("analysis: refused (exit 3): unstitched seam: 1 edge where hexes meet ", 0), 0u)
      << analyze.output;
  const CliRun constraints = run_hexproof("constraints " + path.string(), false);
  EXPECT_EQ(constraints.exit_code, cli::kExitRefused) << constraints.output;
  EXPECT_EQ(line(constraints.output, 1).rfind("analysis: refused (exit 3): ", 0), 0u) << constraints.output;
  const CliRun json = run_hexproof("analyze " + path.string() + " --json -", false);
  EXPECT_EQ(json.exit_code, cli::kExitRefused);
  const auto doc = nlohmann::json::parse(json.output);
  EXPECT_EQ(doc["analysis"]["done"], false);
  EXPECT_EQ(line(analyze.output, 1), "analysis: refused (exit 3): " + doc["analysis"]["reason"].get<std::string>());
  // validate checks it and finds it invalid: that is 1, not a refusal.
  EXPECT_EQ(run_hexproof("validate " + path.string()).exit_code, cli::kExitInvalid);
}

TEST(ExitCodes, InvalidButAnalysableIsOneAndUnreadableIsTwo) {
  HexMesh m = testing::single_hex();
  m.coords[3 * 6 + 2] = -2.0;  // corner 6 far below the bottom face: inverted, still analysable
  const auto path = testing::write_temp("exit_codes_inverted.mesh", "");
  write_mesh(m, path);
  const CliRun r = run_hexproof("analyze " + path.string(), false);
  EXPECT_EQ(r.exit_code, cli::kExitInvalid) << r.output;
  EXPECT_EQ(r.output.find("refused"), std::string::npos) << r.output;
  EXPECT_EQ(run_hexproof("analyze /nonexistent/none.mesh").exit_code, cli::kExitUnreadable);
}

TEST(ExitCodes, HelpListsTheFourCodes) {
  const CliRun r = run_hexproof("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find(cli::kExitCodesHelp), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexproof
