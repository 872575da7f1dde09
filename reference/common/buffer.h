// Buffer<T>: a std::vector whose elements are left uninitialised on resize (for arrays that
// are written in full right after), and whose large blocks ask Linux for transparent huge
// pages. On the million-hex path most of the time otherwise goes to zero-filling memory and to
// page faults on first touch.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "reference/common/huge_pages.h"

namespace hexproof::detail {

template <class T>
struct BufferAllocator {
  using value_type = T;
  BufferAllocator() noexcept = default;
  template <class U>
  BufferAllocator(const BufferAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (wants_huge_pages(bytes)) {
      // Aligned and rounded up to whole huge pages, so every page of the block is advised.
      const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
      void* p = std::aligned_alloc(kHugePageBytes, rounded);
      if (!p) throw std::bad_alloc();
      advise_huge_pages(p, rounded);
      return static_cast<T*>(p);
    }
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (wants_huge_pages(n * sizeof(T))) {
      std::free(p);
    } else {
      std::allocator<T>().deallocate(p, n);
    }
  }
  // Value-initialisation becomes default-initialisation: no zero fill for trivial types.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const BufferAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using Buffer = std::vector<T, BufferAllocator<T>>;

}  // namespace hexproof::detail
