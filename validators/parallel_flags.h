// A per-element test run in parallel (TBB), its answers kept per element, so the caller reports
// in element order exactly as a sequential loop would, whatever the thread count. Each worker
// has its own `Scratch` (reused buffers); the flags cost one byte per element.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace hexproof::validators {

// test(i, scratch) -> a small bit set for element i (0: nothing to report).
template <class Scratch, class Test>
std::vector<std::uint8_t> parallel_flags(std::size_t n, Test test) {
  std::vector<std::uint8_t> flags(n);
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    Scratch& s = scratch.local();
    for (std::size_t i = r.begin(); i < r.end(); ++i) flags[i] = test(i, s);
  });
  return flags;
}

struct NoScratch {};

}  // namespace hexproof::validators
