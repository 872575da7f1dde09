// The binary restarts itself once with glibc's heap huge pages (cli/huge_page_heap.h). Its own
// environment is what it reads through a link to /proc/self/environ: a file it cannot parse,
// whose first entry the parse error quotes.
#include "cli/huge_page_heap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/run_hexproof.h"
#include "cli/sanitized_build.h"
#include "support/test_meshes.h"

namespace hexproof::cli {
namespace {

TEST(HugePageHeap, TheTunablesAreAddedOnceAndAUsersChoiceKept) {
  const std::string ours = "glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864";
  EXPECT_EQ(huge_page_tunables(nullptr), ours);
  EXPECT_EQ(huge_page_tunables(""), ours);
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3"), "glibc.malloc.check=3:" + ours);
  EXPECT_EQ(huge_page_tunables(ours.c_str()), "");  // after the restart: no second one
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3:glibc.malloc.hugetlb=0"), "");
  // The user's own top pad stays the only one.
  EXPECT_EQ(huge_page_tunables("glibc.malloc.top_pad=0"), "glibc.malloc.top_pad=0:glibc.malloc.hugetlb=1");
  // A longer name that starts with the tunable's is another tunable.
  EXPECT_EQ(huge_page_tunables("glibc.malloc.hugetlbx=2"), "glibc.malloc.hugetlbx=2:" + ours);
  EXPECT_EQ(huge_page_tunables("glibc.malloc.top_padding=1"), "glibc.malloc.top_padding=1:" + ours);
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3", false), "glibc.malloc.check=3:glibc.malloc.hugetlb=1");
}

// The first entry of the environment the binary ran its command in, started with only `env`
// ("" when that environment is empty).
std::string first_entry_seen(const std::string& env) {
  const std::filesystem::path dir = testing::fresh_dir("heap", "environ");
  std::filesystem::create_directories(dir);
  const std::filesystem::path link = dir / "environ.vtk";
  std::filesystem::create_symlink("/proc/self/environ", link);
  const auto r = testing::run_hexproof_with_env(env, "validate " + link.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::size_t at = r.output.find("found '");
  if (at == std::string::npos) return "(no quote) " + r.output;
  const std::size_t end = std::min(r.output.find("\\x00", at), r.output.find('\'', at + 7));
  return r.output.substr(at + 7, end - at - 7);
}

TEST(HugePageHeap, TheBinaryRunsWithTheTunableUnlessTurnedOff) {
#if defined(HEXPROOF_SANITIZED_BUILD)
  const std::string restarted = "";  // the sanitizer's allocator stays in charge: no restart
#else
  // glibc 2.36 ends the variable after the first pair it takes, so the quote (up to the NUL)
  // shows that pair alone; later ones leave the value whole. Either way it starts with the
  // huge-page pair; huge_page_tunables' test holds the whole value.
  const std::string restarted = "GLIBC_TUNABLES=glibc.malloc.hugetlb=1";
#endif
  // An empty environment: the restart's variable is then its first entry.
  const std::string seen = first_entry_seen("");
  EXPECT_EQ(seen.substr(0, restarted.size()), restarted) << seen;
  if (restarted.empty()) {
    EXPECT_EQ(seen, "");
  }
  EXPECT_EQ(first_entry_seen("HEXPROOF_HEAP_HUGE_PAGES=0"), "HEXPROOF_HEAP_HUGE_PAGES=0");
  EXPECT_EQ(first_entry_seen("GLIBC_TUNABLES=glibc.malloc.hugetlb=0"), "GLIBC_TUNABLES=glibc.malloc.hugetlb=0");
}

// The dynamic loader this test runs under (the binary has the same), from the process's maps.
std::string dynamic_loader() {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    const std::size_t at = line.find('/');
    if (at != std::string::npos && line.find("/ld-linux") != std::string::npos) return line.substr(at);
  }
  return "";
}

TEST(HugePageHeap, StartedThroughTheLoaderTheBinaryRunsWithoutARestart) {
  // /proc/self/exe is then the loader: restarting it would take the command for the program.
  const std::string loader = dynamic_loader();
  ASSERT_FALSE(loader.empty()) << "no ld-linux in /proc/self/maps";
  const auto mesh = testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / "Rocket.mesh";
  // LeakSanitizer counts the loader's own bookkeeping of a program started this way as a leak.
  const auto r = testing::run_hexproof_command("ASAN_OPTIONS=detect_leaks=0 " + loader + " " +
                                               testing::hexproof_binary() + " validate " + mesh.string() + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("385 hexes"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexproof::cli
