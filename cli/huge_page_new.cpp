// The hexproof binary's global operator new: a block of 4 MiB or more is marked for transparent
// huge pages (madvise MADV_HUGEPAGE) on Linux, where THP is commonly "madvise only". The analysis
// keeps its per-element arrays in std::vectors of megabytes; first touch of such an array page by
// 4 KiB page was a third of the 1M-hex grid's analysis on a VM where page faults are dear (2.50 s
// -> about 1.8 s with glibc's own glibc.malloc.hugetlb=1, the same peak). Only the binary: a
// library user keeps their own operator new. Sanitizer builds keep theirs, which check new/delete
// pairing.
#include <cstddef>
#include <cstdlib>
#include <new>

#include "cli/sanitized_build.h"

#if defined(__linux__) && !defined(HEXPROOF_SANITIZED_BUILD)
#include <sys/mman.h>
#if defined(MADV_HUGEPAGE)
#define HEXPROOF_HUGE_PAGE_NEW 1
#endif
#endif

#if defined(HEXPROOF_HUGE_PAGE_NEW)
#include "reference/common/huge_pages.h"

namespace {

void* allocate(std::size_t bytes) {
  void* p = std::malloc(bytes == 0 ? 1 : bytes);
  if (!p) throw std::bad_alloc();
  // The whole huge pages inside the block: malloc's own header and the block's tail stay small.
  if (hexproof::detail::wants_huge_pages(bytes)) hexproof::detail::advise_huge_pages(p, bytes);
  return p;
}

}  // namespace

void* operator new(std::size_t bytes) { return allocate(bytes); }
void* operator new[](std::size_t bytes) { return allocate(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#endif
