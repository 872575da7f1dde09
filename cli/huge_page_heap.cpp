#include "cli/huge_page_heap.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "cli/sanitized_build.h"

#if defined(__linux__) && defined(__GLIBC__) && !defined(HEXPROOF_SANITIZED_BUILD)
#include <sys/auxv.h>
#include <unistd.h>
#define HEXPROOF_HUGE_PAGE_HEAP 1
#endif

namespace hexproof::cli {

namespace {
constexpr std::string_view kTunable = "glibc.malloc.hugetlb";
}  // namespace

std::string huge_page_tunables(const char* current) {
  const std::string_view now = current == nullptr ? std::string_view{} : std::string_view{current};
  for (std::size_t at = 0; at <= now.size();) {
    const std::size_t end = std::min(now.find(':', at), now.size());
    const std::string_view pair = now.substr(at, end - at);
    if (pair.substr(0, pair.find('=')) == kTunable) return {};
    at = end + 1;
  }
  std::string out(now);
  if (!out.empty()) out += ':';
  out += kTunable;
  out += "=1";
  return out;
}

void restart_with_huge_page_heap(char** argv) {
#if defined(HEXPROOF_HUGE_PAGE_HEAP)
  if (argv == nullptr || argv[0] == nullptr) return;
  if (const char* off = std::getenv("HEXPROOF_HEAP_HUGE_PAGES"); off != nullptr && std::strcmp(off, "0") == 0) return;
  if (getauxval(AT_SECURE) != 0) return;  // setuid: glibc ignores the tunable, the restart would repeat
  // valgrind runs its tools through a preloaded core; an exec would leave the tool behind.
  if (const char* preload = std::getenv("LD_PRELOAD"); preload != nullptr && std::strstr(preload, "vgpreload") != nullptr)
    return;
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = huge_page_tunables(before);
  if (tunables.empty()) return;
  const std::string kept = before == nullptr ? std::string() : std::string(before);
  if (::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // No restart (no /proc, say): the run goes on with the environment it was given.
  if (before == nullptr) {
    ::unsetenv("GLIBC_TUNABLES");
  } else {
    ::setenv("GLIBC_TUNABLES", kept.c_str(), 1);
  }
#else
  (void)argv;
#endif
}

}  // namespace hexproof::cli
