// Asking Linux for transparent huge pages on a large block (madvise MADV_HUGEPAGE), where THP is
// commonly "madvise only". First touch of a big per-element array by 4 KiB pages costs a third of
// a million-hex analysis on a VM where page faults are dear. One rule for the two allocators that
// use it: Buffer (reference/common/buffer.h) and the binary's operator new (cli/huge_page_new.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hexproof::detail {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// Whether a block of `bytes` is worth advising: at least two huge pages, so at least one whole
// page lies inside it wherever malloc puts it.
constexpr bool wants_huge_pages(std::size_t bytes) { return bytes >= 2 * kHugePageBytes; }

// The whole huge pages inside the block at address `at` of `bytes`: from at + skip, `length`
// bytes (0 when none fits).
struct HugePageSpan {
  std::size_t skip = 0;
  std::size_t length = 0;
};
constexpr HugePageSpan huge_page_span(std::uintptr_t at, std::size_t bytes) {
  const std::size_t misalign = at % kHugePageBytes;
  const std::size_t skip = misalign == 0 ? 0 : kHugePageBytes - misalign;
  if (bytes <= skip) return {};
  return {skip, (bytes - skip) / kHugePageBytes * kHugePageBytes};
}

// Marks the whole huge pages inside [p, p + bytes); only a hint, so its result is ignored.
inline void advise_huge_pages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const HugePageSpan span = huge_page_span(reinterpret_cast<std::uintptr_t>(p), bytes);
  if (span.length > 0) ::madvise(static_cast<char*>(p) + span.skip, span.length, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace hexproof::detail
