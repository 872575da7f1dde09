// `hexproof explore` and the explorer.html of `analyze --out`, from the outside.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/run_hexproof.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

using testing::CliRun;
using testing::fresh_dir;
using testing::run_hexproof;
using testing::slurp;

const std::string kRocket = (testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").string();

TEST(ExploreCli, DefaultPageNameInTheCurrentFolderIsPrinted) {
  const auto dir = fresh_dir("explore", "default");
  std::filesystem::create_directories(dir);
  const CliRun r = run_hexproof("explore " + kRocket + " -o " + (dir / "Rocket.explorer.html").string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, (dir / "Rocket.explorer.html").string() + "\n");
  const CliRun d = run_hexproof("explore " + kRocket, false);  // no -o: <stem>.explorer.html here
  ASSERT_EQ(d.exit_code, 0) << d.output;
  EXPECT_EQ(d.output, "Rocket.explorer.html\n");
  EXPECT_EQ(slurp("Rocket.explorer.html"), slurp(dir / "Rocket.explorer.html"));  // deterministic
  std::filesystem::remove("Rocket.explorer.html");
  const std::string page = slurp(dir / "Rocket.explorer.html");
  EXPECT_EQ(page.find("__HEXPROOF_EXPLORER_DATA__"), std::string::npos);
  EXPECT_NE(page.find("<script id=\"hexproof-data\""), std::string::npos);
}

// A hex with a repeated vertex is read but cannot be analysed: exit 3, and the page still shows
// the validation.
TEST(ExploreCli, NonAnalysableMeshStillGetsAPageAndExitThree) {
  const auto dir = fresh_dir("explore", "invalid");
  const auto mesh = testing::write_temp("explore_repeated.mesh",
                                        "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n"
                                        "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
                                        "Hexahedra\n1\n1 2 3 4 5 6 7 7 0\nEnd\n");
  const CliRun r = run_hexproof("explore " + mesh.string() + " -o " + (dir / "p.html").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "p.html"));
}

TEST(ExploreCli, UnreadableMeshIsTwoAndWritesNothing) {
  const auto dir = fresh_dir("explore", "unreadable");
  const CliRun r = run_hexproof("explore /nonexistent/none.mesh -o " + (dir / "p.html").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/none.mesh"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.html"));
}

// #17's size target, guarded: on genus3 (the largest shared-corpus octree mesh, 45k hexes)
// the page carries at most 40 bytes per hex. The page's bytes are the same for the same build,
// so this checks what the page carries, not a timing. genus3 sits close to the limit: an array
// added to the page without making room shows here first. (A small mesh's page is mostly the
// 280 KB of code; the target is for the octree meshes.)
TEST(ExploreCli, TheOctreePageCarriesAtMostFortyBytesPerHex) {
  if (!testing::shared_corpus_present()) GTEST_SKIP() << "shared corpus absent (" << testing::shared_corpus() << ")";
  const std::string mesh = (testing::shared_corpus() / "2024_Tong_HybridOctreeHex/genus3.vtk").string();
  const CliRun info = run_hexproof("validate " + mesh + " --json -", false);
  ASSERT_EQ(info.exit_code, 0) << info.output.substr(0, 400);
  const auto hexes = nlohmann::json::parse(info.output).at("mesh").at("hexes").get<std::uint64_t>();
  ASSERT_GT(hexes, 40000u);
  const auto page = fresh_dir("explore", "size") / "genus3.html";
  const CliRun r = run_hexproof("explore " + mesh + " -o " + page.string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LE(std::filesystem::file_size(page), 40 * hexes) << hexes << " hexes";
}

TEST(ExploreCli, AnalyzeOutWritesTheExplorerAndReportLinksIt) {
  const auto dir = fresh_dir("explore", "analyze-out");
  const CliRun r = run_hexproof("analyze " + kRocket + " --out " + dir.string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(std::filesystem::file_size(dir / "explorer.html"), 100000u);
  EXPECT_NE(slurp(dir / "report.md").find("[explorer.html](explorer.html)"), std::string::npos);
}

}  // namespace
}  // namespace hexproof
