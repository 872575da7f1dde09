#include "validators/coincident_points.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace hexproof::validators {
namespace {

using u32 = std::uint32_t;
using u64 = std::uint64_t;

// splitmix64's finaliser: every input bit moves every output bit.
u64 mix(u64 x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// A hash of the exact point: points that compare equal hash alike (0.0 stands for -0.0).
u64 point_hash(const double* p) {
  u64 h = 0;
  for (int k = 0; k < 3; ++k) {
    const double x = p[k] == 0.0 ? 0.0 : p[k];
    u64 bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    h = mix(h ^ bits ^ static_cast<u64>(k));
  }
  return h;
}

bool same_point(const double* a, const double* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

// Buckets up to this size are compared pair by pair; larger ones are sorted first.
constexpr std::size_t kPairwise = 16;

// Flags the vertices of one bucket that share their point with another of the bucket.
void flag_bucket(std::span<const double> coords, std::span<u32> bucket, std::vector<std::uint8_t>& flags) {
  const double* c = coords.data();
  if (bucket.size() <= kPairwise) {
    for (std::size_t i = 0; i < bucket.size(); ++i) {
      for (std::size_t j = i + 1; j < bucket.size(); ++j) {
        if (!same_point(c + 3 * std::size_t{bucket[i]}, c + 3 * std::size_t{bucket[j]})) continue;
        flags[bucket[i]] = 1;
        flags[bucket[j]] = 1;
      }
    }
    return;
  }
  std::sort(bucket.begin(), bucket.end(), [c](u32 a, u32 b) {
    for (int k = 0; k < 3; ++k) {
      const double x = c[3 * std::size_t{a} + k], y = c[3 * std::size_t{b} + k];
      if (x != y) return x < y;
    }
    return a < b;
  });
  for (std::size_t i = 0; i < bucket.size();) {
    std::size_t j = i + 1;
    while (j < bucket.size() && same_point(c + 3 * std::size_t{bucket[j]}, c + 3 * std::size_t{bucket[i]})) ++j;
    if (j - i > 1) {
      for (std::size_t k = i; k < j; ++k) flags[bucket[k]] = 1;
    }
    i = j;
  }
}

}  // namespace

std::vector<std::uint8_t> coincident_point_flags(std::span<const double> coords,
                                                 std::span<const std::uint8_t> candidate) {
  const std::size_t n = coords.size() / 3;
  std::vector<std::uint8_t> flags(n, 0);
  const std::size_t buckets = std::bit_ceil(std::max<std::size_t>(n, 1));
  auto bucket_of = [&](std::size_t v) { return static_cast<std::size_t>(point_hash(&coords[3 * v]) & (buckets - 1)); };
  // A counting sort of the candidates by bucket, both passes in parallel: the counts are the same
  // whatever the order of the increments, and the order of a bucket's items does not matter
  // (flag_bucket compares all pairs, or sorts by point and id).
  auto each_candidate = [&](auto f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t v = r.begin(); v < r.end(); ++v) {
        if (candidate[v] != 0) f(v, bucket_of(v));
      }
    });
  };
  std::vector<u32> offsets(buckets + 1, 0);
  each_candidate([&](std::size_t, std::size_t b) {
    std::atomic_ref<u32>(offsets[b + 1]).fetch_add(1, std::memory_order_relaxed);
  });
  for (std::size_t b = 0; b < buckets; ++b) offsets[b + 1] += offsets[b];
  std::vector<u32> items(offsets[buckets]);
  {
    std::vector<u32> cursor(offsets.begin(), offsets.end() - 1);
    each_candidate([&](std::size_t v, std::size_t b) {
      items[std::atomic_ref<u32>(cursor[b]).fetch_add(1, std::memory_order_relaxed)] = static_cast<u32>(v);
    });
  }
  // Each vertex is in one bucket, so the tasks write disjoint flags.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, buckets, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t b = r.begin(); b < r.end(); ++b) {
      if (offsets[b + 1] - offsets[b] < 2) continue;
      flag_bucket(coords, std::span<u32>(items.data() + offsets[b], items.data() + offsets[b + 1]), flags);
    }
  });
  return flags;
}

}  // namespace hexproof::validators
