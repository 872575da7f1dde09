// The binary restarts itself once with glibc's heap huge pages (cli/huge_page_heap.h). Its own
// environment is what it reads through a link to /proc/self/environ: a file it cannot parse,
// whose first entry the parse error quotes.
#include "cli/huge_page_heap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli/sanitized_build.h"
#include "run_hexproof.h"

namespace hexproof::cli {
namespace {

TEST(HugePageHeap, TheTunableIsAddedOnceAndAUsersChoiceKept) {
  EXPECT_EQ(huge_page_tunables(nullptr), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(huge_page_tunables(""), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3"), "glibc.malloc.check=3:glibc.malloc.hugetlb=1");
  EXPECT_EQ(huge_page_tunables("glibc.malloc.hugetlb=1"), "");  // after the restart: no second one
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3:glibc.malloc.hugetlb=0"), "");
  // A longer name that starts with the tunable's is another tunable.
  EXPECT_EQ(huge_page_tunables("glibc.malloc.hugetlbx=2"), "glibc.malloc.hugetlbx=2:glibc.malloc.hugetlb=1");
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
  const std::string restarted = "GLIBC_TUNABLES=glibc.malloc.hugetlb=1";
#endif
  // An empty environment: the restart's variable is then its first entry.
  EXPECT_EQ(first_entry_seen(""), restarted);
  EXPECT_EQ(first_entry_seen("HEXPROOF_HEAP_HUGE_PAGES=0"), "HEXPROOF_HEAP_HUGE_PAGES=0");
  EXPECT_EQ(first_entry_seen("GLIBC_TUNABLES=glibc.malloc.hugetlb=0"), "GLIBC_TUNABLES=glibc.malloc.hugetlb=0");
}

}  // namespace
}  // namespace hexproof::cli
