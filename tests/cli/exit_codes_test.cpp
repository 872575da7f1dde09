// Exit codes (cli/exit_codes.h): 1 analysed (or validated) and invalid, 2 unreadable or bad
// usage, 3 read but the structure cannot be analysed, with the reason in the text's first lines,
// 4 an internal error (cli/error_exit.h maps each exception type to its code).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/error_exit.h"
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

TEST(ExitCodes, UsageErrorIsTwo) {
  const auto path = testing::write_temp("exit_codes_usage.mesh", "");
  write_mesh(testing::single_hex(), path);
  const auto out = testing::write_temp("exit_codes_usage_out.mesh", "");
  const CliRun r = run_hexproof("generate pillow " + path.string() + " --hexes 5 -o " + out.string());
  EXPECT_EQ(r.exit_code, cli::kExitUnreadable) << r.output;
  EXPECT_NE(r.output.find("--hexes: hex 5 does not exist"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

// error_exit for the exception `thrown` throws.
template <class Thrower>
cli::ErrorExit exit_of(Thrower thrown) {
  try {
    thrown();
  } catch (...) {
    return cli::error_exit(std::current_exception(), "out of memory while processing m.mesh");
  }
  ADD_FAILURE() << "nothing was thrown";
  return {};
}

TEST(ExitCodes, EachErrorTypeHasItsCode) {
  const cli::ErrorExit usage = exit_of([] { throw UsageError("--box takes 6 numbers"); });
  EXPECT_EQ(usage.code, cli::kExitUnreadable);
  EXPECT_EQ(usage.message, "hexproof: error: --box takes 6 numbers");
  EXPECT_EQ(exit_of([] { throw InputError("cut: the surface is not closed"); }).code, cli::kExitUnreadable);
  const cli::ErrorExit parse = exit_of([] { throw ParseError::at_line("m.mesh", 7, "bad count"); });
  EXPECT_EQ(parse.code, cli::kExitUnreadable);
  EXPECT_EQ(parse.message, "hexproof: error: m.mesh:7: bad count");
  const cli::ErrorExit invalid = exit_of([] { throw InvalidMeshError("a face in three hexes"); });
  EXPECT_EQ(invalid.code, cli::kExitInvalid);
  EXPECT_EQ(invalid.message, "hexproof: invalid mesh: a face in three hexes");
  const cli::ErrorExit memory = exit_of([] { throw std::bad_alloc(); });
  EXPECT_EQ(memory.code, cli::kExitUnreadable);
  EXPECT_EQ(memory.message, "hexproof: error: out of memory while processing m.mesh");
  // The standard library's argument errors come from reading a user's text: not a bug.
  EXPECT_EQ(exit_of([] { throw std::out_of_range("stoul"); }).code, cli::kExitUnreadable);
  EXPECT_EQ(exit_of([] { throw std::runtime_error("cannot open x"); }).code, cli::kExitUnreadable);
}

TEST(ExitCodes, InternalErrorHasItsOwnCodeAndAsksForAReport) {
  const cli::ErrorExit internal = exit_of([] { throw InternalError("octree template point off the lattice"); });
  EXPECT_EQ(internal.code, cli::kExitInternal);
  EXPECT_EQ(internal.message.rfind("hexproof: internal error: octree template point off the lattice; ", 0), 0u)
      << internal.message;
  EXPECT_NE(internal.message.find(cli::kBugReportRequest), std::string::npos);
  // A broken precondition thrown as a plain std::logic_error is hexproof's too.
  EXPECT_EQ(exit_of([] { throw std::logic_error("JsonWriter: a key outside an object"); }).code, cli::kExitInternal);
  EXPECT_EQ(exit_of([] { throw 42; }).code, cli::kExitInternal);
  EXPECT_NE(cli::kExitInternal, cli::kExitUnreadable);
  EXPECT_EQ(cli::exit_code_meaning(cli::kExitInternal), "internal error");
  EXPECT_FALSE(cli::mesh_was_read(cli::kExitInternal));  // the survey counts it as a failure
}

TEST(ExitCodes, HelpListsEveryCode) {
  const CliRun r = run_hexproof("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find(cli::kExitCodesHelp), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexproof
