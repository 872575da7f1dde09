#include "cli/memory_limit.h"

#include <sys/resource.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <charconv>
#include <cmath>
#include <string>

namespace hexproof::cli {

std::optional<std::uint64_t> parse_byte_size(std::string_view text) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || !(value >= 0) || end == text.data()) return std::nullopt;
  std::string_view unit(end, static_cast<std::size_t>(text.data() + text.size() - end));
  if (unit.ends_with("iB")) {
    unit.remove_suffix(2);
  } else if (unit.ends_with("B") && unit.size() == 2) {
    unit.remove_suffix(1);
  }
  double scale = 1;
  if (unit == "K" || unit == "k") {
    scale = 1024.0;
  } else if (unit == "M") {
    scale = 1024.0 * 1024;
  } else if (unit == "G") {
    scale = 1024.0 * 1024 * 1024;
  } else if (unit == "T") {
    scale = 1024.0 * 1024 * 1024 * 1024;
  } else if (!unit.empty() && unit != "B") {
    return std::nullopt;
  }
  const double bytes = std::floor(value * scale);
  if (bytes >= 1.8e19) return std::nullopt;  // past what 64 bits hold
  return static_cast<std::uint64_t>(bytes);
}

bool limit_memory(std::uint64_t bytes) {
#if defined(__GLIBC__)
  // Under a cap the heap grows by glibc's default step again, not the huge-page restart's 64 MiB
  // (cli/huge_page_heap.cpp): a step that size could take the room a thread's stack needs.
  mallopt(M_TOP_PAD, 128 * 1024);
#endif
  struct rlimit limit {};
  limit.rlim_cur = static_cast<rlim_t>(bytes);
  limit.rlim_max = static_cast<rlim_t>(bytes);
  return ::setrlimit(RLIMIT_DATA, &limit) == 0;
}

void return_large_blocks_when_freed() {
#if defined(__GLIBC__)
  // Setting the threshold also fixes it (no more raising) and sets the trim threshold to match.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

bool keeps_freed_memory(std::size_t hexes) { return hexes < 250'000; }

void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

}  // namespace hexproof::cli
