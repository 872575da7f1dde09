#include "cli/huge_page_heap.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>

#include "cli/sanitized_build.h"

#if defined(__linux__) && defined(__GLIBC__) && !defined(HEXPROOF_SANITIZED_BUILD)
#include <sys/auxv.h>
#include <sys/resource.h>
#include <unistd.h>
#define HEXPROOF_HUGE_PAGE_HEAP 1
#endif

namespace hexproof::cli {

namespace {
constexpr std::string_view kTunable = "glibc.malloc.hugetlb";
// The heap grows by this much beyond each request (glibc's default is 128 KiB). A huge page is
// given on first touch only to a 2 MiB range that lies wholly inside the heap, so with small
// steps the heap's newest part is always a tail of 4 KiB pages, each its own fault: genus3.vtk's
// `explore` took 15.8k page faults with the default and 1.5k with 64 MiB (the whole run 0.98 ->
// 0.68 s of CPU, the same peak memory: untouched pages are not resident).
constexpr std::string_view kTopPad = "glibc.malloc.top_pad";
constexpr std::string_view kTopPadBytes = "67108864";

bool names(std::string_view tunables, std::string_view name) {
  for (std::size_t at = 0; at <= tunables.size();) {
    const std::size_t end = std::min(tunables.find(':', at), tunables.size());
    const std::string_view pair = tunables.substr(at, end - at);
    if (pair.substr(0, pair.find('=')) == name) return true;
    at = end + 1;
  }
  return false;
}
}  // namespace

std::string huge_page_tunables(const char* current, bool with_top_pad) {
  const std::string_view now = current == nullptr ? std::string_view{} : std::string_view{current};
  if (names(now, kTunable)) return {};
  std::string out(now);
  if (!out.empty()) out += ':';
  out += kTunable;
  out += "=1";
  if (with_top_pad && !names(now, kTopPad)) {
    out += ':';
    out += kTopPad;
    out += '=';
    out += kTopPadBytes;
  }
  return out;
}

#if defined(HEXPROOF_HUGE_PAGE_HEAP)
namespace {
// A cap on the address space or the data segment (a survey's --memory-limit, ulimit -v): the
// heap then keeps glibc's default growth step, which a 64 MiB one could overrun.
bool memory_capped() {
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit limit {};
    if (::getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) return true;
  }
  return false;
}

// Set across the restart: the restarted process knows it is one (whatever glibc does with
// GLIBC_TUNABLES), and puts back what GLIBC_TUNABLES was, so that the programs it starts (a
// survey's children, rsvg-convert) get the user's environment.
constexpr const char* kRestarted = "HEXPROOF_HEAP_RESTARTED";
constexpr const char* kTunablesBefore = "HEXPROOF_HEAP_TUNABLES_BEFORE";

std::optional<std::string> env_value(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? std::nullopt : std::optional<std::string>(v);
}

// GLIBC_TUNABLES as it was (`before`; nullopt: unset), and the restart's own variables gone.
void put_back(const std::optional<std::string>& before) {
  if (before) {
    ::setenv("GLIBC_TUNABLES", before->c_str(), 1);
  } else {
    ::unsetenv("GLIBC_TUNABLES");
  }
  ::unsetenv(kRestarted);
  ::unsetenv(kTunablesBefore);
}
}  // namespace
#endif

void restart_with_huge_page_heap(char** argv) {
#if defined(HEXPROOF_HUGE_PAGE_HEAP)
  if (std::getenv(kRestarted) != nullptr) {
    put_back(env_value(kTunablesBefore));
    return;
  }
  if (argv == nullptr || argv[0] == nullptr) return;
  if (const char* off = std::getenv("HEXPROOF_HEAP_HUGE_PAGES"); off != nullptr && std::strcmp(off, "0") == 0) return;
  if (getauxval(AT_SECURE) != 0) return;  // setuid: glibc ignores the tunable
  // Started as `ld.so hexproof ...` (or statically linked): /proc/self/exe is the loader, which
  // would take argv[1] for the program.
  if (getauxval(AT_BASE) == 0) return;
  // valgrind runs its tools through a preloaded core; an exec would leave the tool behind.
  if (const char* preload = std::getenv("LD_PRELOAD");
      preload != nullptr && std::strstr(preload, "vgpreload") != nullptr)
    return;
  const std::optional<std::string> before = env_value("GLIBC_TUNABLES");
  const std::string tunables = huge_page_tunables(before ? before->c_str() : nullptr, !memory_capped());
  if (tunables.empty()) return;
  if (::setenv("GLIBC_TUNABLES", tunables.c_str(), 1) == 0 && ::setenv(kRestarted, "1", 1) == 0 &&
      (!before || ::setenv(kTunablesBefore, before->c_str(), 1) == 0))
    ::execv("/proc/self/exe", argv);
  // No restart (no /proc, say): the run goes on with the environment it was given.
  put_back(before);
#else
  (void)argv;
#endif
}

}  // namespace hexproof::cli
