// `hexproof tour` from the outside: the stop list, the pages and the index, one stop alone,
// the same bytes twice, and an unknown stop refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_hexproof.h"

namespace hexproof {
namespace {

using testing::CliRun;
using testing::fresh_dir;
using testing::run_hexproof;
using testing::slurp;

std::vector<std::string> listed_names() {
  const CliRun r = run_hexproof("tour --list", false);
  EXPECT_EQ(r.exit_code, 0);
  std::vector<std::string> names;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) names.push_back(line.substr(0, line.find('\t')));
  return names;
}

TEST(TourCli, ListNamesEveryStopWithTitleAndCitation) {
  const CliRun r = run_hexproof("tour --list", false);
  ASSERT_EQ(r.exit_code, 0);
  const auto names = listed_names();
  ASSERT_EQ(names.size(), 18u);
  EXPECT_EQ(names.front(), "grid");
  EXPECT_NE(r.output.find("pillow\tPillowing"), std::string::npos);
  EXPECT_NE(r.output.find("[SJ08] §3.2.1.1"), std::string::npos);
}

TEST(TourCli, WritesIndexAndOnePagePerStopTheSameTwice) {
  const auto dir = fresh_dir("tour", "all");
  const CliRun r = run_hexproof("tour -o " + dir.string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, (dir / "index.html").string() + "\n");
  const std::string index = slurp(dir / "index.html");
  for (const std::string& name : listed_names()) {
    EXPECT_TRUE(std::filesystem::exists(dir / (name + ".html"))) << name;
    EXPECT_NE(index.find("href=\"" + name + ".html\""), std::string::npos) << name;
  }
  const auto again = fresh_dir("tour", "again");
  ASSERT_EQ(run_hexproof("tour -o " + again.string(), false).exit_code, 0);
  EXPECT_EQ(slurp(again / "index.html"), index);
  EXPECT_EQ(slurp(again / "pillow.html"), slurp(dir / "pillow.html"));
  // One stop alone is the same page.
  const auto one = dir / "one.html";
  ASSERT_EQ(run_hexproof("tour --stop pillow -o " + one.string(), false).exit_code, 0);
  EXPECT_EQ(slurp(one), slurp(dir / "pillow.html"));
}

TEST(TourCli, UnknownStopExitsTwoNamingTheStops) {
  const auto dir = fresh_dir("tour", "unknown");
  const CliRun r = run_hexproof("tour --stop nowhere -o " + (dir / "x.html").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no tour stop 'nowhere'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("grid, pillow"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.html"));
}

}  // namespace
}  // namespace hexproof
