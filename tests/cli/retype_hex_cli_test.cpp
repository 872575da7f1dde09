// --retype-hex on the mesh-reading commands: refused without it (exit 2, naming the fix), read
// with a warning counting the retyped cells with it.
#include <gtest/gtest.h>

#include "cli/exit_codes.h"
#include "cli/run_hexproof.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

using testing::CliRun;
using testing::run_hexproof;

// One unit cube typed 10 (tetra) although it has 8 point ids.
std::string cube_typed_tetra() {
  return "# vtk DataFile Version 3.0\nmislabelled\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n"
         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n10\n";
}

TEST(RetypeHexCli, RefusedWithoutTheOptionReadWithAWarningWithIt) {
  const auto path = testing::write_temp("retype_cli.vtk", cube_typed_tetra());
  const CliRun refused = run_hexproof("validate " + path.string());
  EXPECT_EQ(refused.exit_code, cli::kExitUnreadable) << refused.output;
  EXPECT_NE(refused.output.find("carries 8 point ids"), std::string::npos) << refused.output;
  for (const char* cmd : {"validate", "analyze", "constraints"}) {
    const CliRun r = run_hexproof(std::string(cmd) + " --retype-hex " + path.string());
    EXPECT_EQ(r.exit_code, cli::kExitSuccess) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find("warning: " + path.string() + ": 1 cells of 8 point ids"), std::string::npos)
        << cmd << "\n" << r.output;
  }
  const auto out = testing::write_temp("retype_cli_out.mesh", "");
  const CliRun convert = run_hexproof("convert --retype-hex " + path.string() + " " + out.string());
  EXPECT_EQ(convert.exit_code, cli::kExitSuccess) << convert.output;
  EXPECT_EQ(run_hexproof("validate " + out.string()).exit_code, cli::kExitSuccess);
}

}  // namespace
}  // namespace hexproof
