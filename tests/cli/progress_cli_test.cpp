// `--progress`: one stage per line, in pipeline order, and percentage lines inside a stage once
// it has run past the threshold (moved to 0 s here, so nothing depends on timing).
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_hexproof.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

using testing::run_hexproof;

struct ProgressLine {
  std::string stage;
  int percent = -1;  // -1 on a stage's closing line
};

// The progress lines of `analyze --progress` on a small shipped mesh, checked for their format.
std::vector<ProgressLine> progress_lines(const char* percent_after) {
  ::setenv("HEXPROOF_PROGRESS_PERCENT_AFTER", percent_after, 1);
  const auto mesh = testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / "Rocket.mesh";
  const auto r = run_hexproof("analyze " + mesh.string() + " --progress --json /dev/null");
  ::unsetenv("HEXPROOF_PROGRESS_PERCENT_AFTER");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::regex done(R"(hexproof: (.+) [0-9]+\.[0-9]{3} s)");
  const std::regex percent(R"(hexproof: (.+) \.\.\. ([0-9]{1,3})% \([0-9]+\.[0-9] s\))");
  std::vector<ProgressLine> out;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("hexproof: ", 0) != 0) continue;
    EXPECT_EQ(line.find("hexproof:", 1), std::string::npos) << "two messages on one line: " << line;
    std::smatch m;
    if (std::regex_match(line, m, percent)) {
      out.push_back({m[1], std::stoi(m[2])});
    } else {
      EXPECT_TRUE(std::regex_match(line, m, done)) << line;
      out.push_back({m[1], -1});
    }
  }
  return out;
}

std::vector<std::string> closed_stages(const std::vector<ProgressLine>& lines) {
  std::vector<std::string> out;
  for (const ProgressLine& l : lines) {
    if (l.percent < 0) out.push_back(l.stage);
  }
  return out;
}

TEST(ProgressCli, EveryStageClosesOnItsOwnLineInPipelineOrder) {
  const auto stages = closed_stages(progress_lines("1e9"));
  ASSERT_EQ(stages.size(), 10u);
  EXPECT_EQ(stages[0].rfind("read ", 0), 0u) << stages[0];
  const std::vector<std::string> rest{"topology",
                                      "validate",
                                      "singularities",
                                      "base complex",
                                      "dual sheets and chords",
                                      "base-complex sheets, relations, main sheets",
                                      "dual surfaces, 2D base complexes, chords, main chords",
                                      "constraints",
                                      "write JSON"};
  EXPECT_EQ(std::vector<std::string>(stages.begin() + 1, stages.end()), rest);
}

TEST(ProgressCli, NoPercentageBeforeTheThreshold) {
  for (const ProgressLine& l : progress_lines("1e9")) EXPECT_LT(l.percent, 0) << l.stage;
}

TEST(ProgressCli, LongStagesCountUpToOneHundredBeforeTheyClose) {
  const auto lines = progress_lines("0");
  EXPECT_EQ(closed_stages(lines).size(), 10u);
  std::vector<std::string> with_percent;
  int last = -1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].percent < 0) {
      last = -1;
      continue;
    }
    EXPECT_GT(lines[i].percent, last) << lines[i].stage;
    EXPECT_LE(lines[i].percent, 100) << lines[i].stage;
    last = lines[i].percent;
    // A percentage belongs to the stage that closes next, and 100% comes right before it.
    std::size_t j = i + 1;
    while (j < lines.size() && lines[j].percent >= 0) ++j;
    ASSERT_LT(j, lines.size());
    EXPECT_EQ(lines[i].stage, lines[j].stage);
    if (j == i + 1) {
      EXPECT_EQ(lines[i].percent, 100) << lines[i].stage;
      with_percent.push_back(lines[i].stage);
    }
  }
  EXPECT_EQ(with_percent, (std::vector<std::string>{"topology", "validate", "dual sheets and chords", "constraints"}));
}

}  // namespace
}  // namespace hexproof
