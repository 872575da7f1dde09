// The thread count bounds the parallel stages and changes no byte of the output.
#include <gtest/gtest.h>

#include <cstdlib>

#include "cli/run_hexproof.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

using testing::run_hexproof;

// A mesh with many sheets and dual surfaces, so that the cover searches split into several
// tasks.
std::string analyze_with(const std::string& threads) {
  const auto mesh = testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / "CAD2.mesh";
  const auto r = run_hexproof(threads + " analyze " + mesh.string() + " --json -", /*merge_stderr=*/false);
  EXPECT_EQ(r.exit_code, 0) << threads;
  return r.output;
}

TEST(ThreadsCli, OneAndTwoThreadsWriteTheSameBytes) {
  const std::string one = analyze_with("--threads 1");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, analyze_with("--threads 2"));
  ::setenv("HEXPROOF_THREADS", "2", 1);
  EXPECT_EQ(one, analyze_with(""));
  ::unsetenv("HEXPROOF_THREADS");
}

TEST(ThreadsCli, BadThreadCountsAreUsageErrors) {
  const auto mesh = testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / "Rocket.mesh";
  EXPECT_EQ(run_hexproof("--threads 0 validate " + mesh.string()).exit_code, 2);
  ::setenv("HEXPROOF_THREADS", "two", 1);
  const auto r = run_hexproof("validate " + mesh.string());
  ::unsetenv("HEXPROOF_THREADS");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("HEXPROOF_THREADS"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexproof
