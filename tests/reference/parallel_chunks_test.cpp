// parallel_chunks, join_rows and parallel_unique_rows: chunks in order whatever the thread
// count, rows joined with their empty rows, each row sorted and distinct as its definition.
#include "reference/common/parallel_chunks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include <tbb/global_control.h>

using namespace hexproof::detail;

namespace hexproof {
namespace {

using Range = std::pair<std::size_t, std::size_t>;

TEST(ParallelChunks, PartsComeInChunkOrderWithAShortLastChunk) {
  const auto parts = parallel_chunks<Range>(10, 3, [](std::size_t b, std::size_t e) { return Range{b, e}; });
  EXPECT_EQ(parts, (std::vector<Range>{{0, 3}, {3, 6}, {6, 9}, {9, 10}}));
  EXPECT_TRUE((parallel_chunks<Range>(0, 3, [](std::size_t b, std::size_t e) { return Range{b, e}; }).empty()));
}

TEST(ParallelChunks, JoinRowsKeepsEmptyRowsAndEmptyParts) {
  Csr<std::uint32_t> a, b, c;
  a.push_row_item(5);
  a.close_row();
  a.close_row();  // an empty row
  c.push_row_item(7);
  c.push_row_item(8);
  c.close_row();
  const Csr<std::uint32_t> joined = join_rows(std::vector<Csr<std::uint32_t>>{a, b, c});
  EXPECT_EQ(joined.offsets, (std::vector<std::uint32_t>{0, 1, 1, 3}));
  EXPECT_EQ(joined.items, (std::vector<std::uint32_t>{5, 7, 8}));
}

// Row r: values (r * k * 7919) % (r % 13 + 1) for k < r % 17, with repeats and out of order.
void gather(std::size_t r, std::vector<std::uint32_t>& items) {
  for (std::size_t k = 0; k < r % 17; ++k) items.push_back(static_cast<std::uint32_t>((r * k * 7919) % (r % 13 + 1)));
}

TEST(ParallelChunks, UniqueRowsAreTheSortedDistinctValuesWhateverTheThreads) {
  const std::size_t rows = 10001;
  Csr<std::uint32_t> expected;
  std::vector<std::uint32_t> v;
  for (std::size_t r = 0; r < rows; ++r) {
    v.clear();
    gather(r, v);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    for (std::uint32_t x : v) expected.push_row_item(x);
    expected.close_row();
  }
  for (const int threads : {1, 4}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    for (const std::size_t chunk : {1u, 64u, 4096u, 20000u}) {
      const Csr<std::uint32_t> got = parallel_unique_rows(rows, chunk, gather);
      EXPECT_EQ(got.offsets, expected.offsets) << threads << " threads, chunk " << chunk;
      EXPECT_EQ(got.items, expected.items) << threads << " threads, chunk " << chunk;
    }
  }
}

}  // namespace
}  // namespace hexproof
