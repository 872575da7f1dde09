// The survey of the whole shared corpus (61 meshes, about a minute on two cores), label `slow`:
// with --jobs 2, every file's row holds the numbers `hexproof analyze` gives on that file. The
// Release suite's cli tests survey the shipped corpus (tests/cli/survey_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli/run_hexproof.h"
#include "cli/survey_support.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

namespace fs = std::filesystem;

TEST(SurveySlow, SharedCorpusTwoAtATimeGivesAnalyzesNumbersForEveryFile) {
  if (!testing::shared_corpus_present()) {
    GTEST_SKIP() << "shared corpus absent (" << testing::shared_corpus()
                 << "): the shipped corpus is surveyed in tests/cli";
  }
  const fs::path out = testing::fresh_dir("survey-slow", "shared");
  const testing::CliRun r = testing::run_hexproof("survey '" + testing::shared_corpus().string() + "' -o " +
                                                  out.string() + " --jobs 2 --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;  // the invalid HexDom meshes are read: a result, not a failure
  const auto rows = testing::survey_rows(testing::slurp(out / "survey.csv"));
  EXPECT_EQ(rows.size(), testing::corpus_meshes(testing::shared_corpus()).size());
  // analyze on every file, two at a time (the files are independent), then compared here.
  std::vector<std::string> files;
  for (const auto& [file, row] : rows) files.push_back(file);
  std::vector<std::pair<nlohmann::json, int>> reports(files.size());
  auto work = [&](std::size_t first) {
    for (std::size_t i = first; i < files.size(); i += 2) reports[i] = testing::analyze_report(files[i]);
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  std::size_t analysed = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    ASSERT_FALSE(reports[i].first.is_discarded()) << files[i];
    const testing::CsvRow& row = rows.at(files[i]);
    testing::expect_row_matches_report(row, reports[i].first, reports[i].second);
    analysed += !row.at("sheets").empty();
  }
  EXPECT_GE(analysed, 55u);
}

}  // namespace
}  // namespace hexproof
