// Csr: rows built by counting (empty rows, emission order inside a row) and rows appended one
// after another.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/ids.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

std::vector<std::uint32_t> row(const Csr<std::uint32_t>& c, std::size_t i) { return {c[i].begin(), c[i].end()}; }

TEST(Csr, DefaultIsEmpty) {
  const Csr<std::uint32_t> c;
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(c.total(), 0u);
  EXPECT_EQ(c.offsets, (std::vector<std::uint32_t>{0}));
}

TEST(Csr, BuildWithNoRowsAndNoItems) {
  int calls = 0;
  const auto c = Csr<std::uint32_t>::build(0, [&](auto) { ++calls; });
  EXPECT_EQ(calls, 2);  // one counting pass, one filling pass
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(c.offsets, (std::vector<std::uint32_t>{0}));
}

TEST(Csr, BuildWithOnlyEmptyRows) {
  const auto c = Csr<std::uint32_t>::build(3, [](auto) {});
  EXPECT_EQ(c.size(), 3u);
  EXPECT_EQ(c.total(), 0u);
  EXPECT_EQ(c.offsets, (std::vector<std::uint32_t>{0, 0, 0, 0}));
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(c[i].empty());
}

TEST(Csr, BuildKeepsEmissionOrderInsideRowsAndLeavesGapsEmpty) {
  // Emitted out of row order and out of value order: row 0 = {7}, row 1 empty, row 2 = {9, 3, 5}
  // in the order emitted (not sorted), row 3 = {1}, row 4 (the last) empty.
  const std::vector<std::pair<std::size_t, std::uint32_t>> pairs{{2, 9}, {0, 7}, {2, 3}, {3, 1}, {2, 5}};
  const auto c = Csr<std::uint32_t>::build(5, [&](auto emit) {
    for (const auto& [r, x] : pairs) emit(r, x);
  });
  EXPECT_EQ(c.size(), 5u);
  EXPECT_EQ(c.total(), 5u);
  EXPECT_EQ(c.offsets, (std::vector<std::uint32_t>{0, 1, 1, 4, 5, 5}));
  EXPECT_EQ(row(c, 0), (std::vector<std::uint32_t>{7}));
  EXPECT_TRUE(c[1].empty());
  EXPECT_EQ(row(c, 2), (std::vector<std::uint32_t>{9, 3, 5}));
  EXPECT_EQ(row(c, 3), (std::vector<std::uint32_t>{1}));
  EXPECT_TRUE(c[4].empty());
  EXPECT_EQ(c.items, (std::vector<std::uint32_t>{7, 9, 3, 5, 1}));
}

TEST(Csr, BuildWithStrongIds) {
  const auto c = Csr<EdgeId>::build(2, [](auto emit) {
    emit(1, EdgeId(4));
    emit(1, EdgeId(2));
  });
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(c[0].empty());
  ASSERT_EQ(c[1].size(), 2u);
  EXPECT_EQ(c[1][0], EdgeId(4));
  EXPECT_EQ(c[1][1], EdgeId(2));
}

TEST(Csr, RowsAppendedInOrder) {
  Csr<std::uint32_t> c;
  c.push_row_item(4);
  c.push_row_item(2);
  c.close_row();
  c.close_row();  // an empty row
  c.push_row_item(8);
  c.close_row();
  EXPECT_EQ(c.size(), 3u);
  EXPECT_EQ(c.offsets, (std::vector<std::uint32_t>{0, 2, 2, 3}));
  EXPECT_EQ(row(c, 0), (std::vector<std::uint32_t>{4, 2}));
  EXPECT_TRUE(c[1].empty());
  EXPECT_EQ(row(c, 2), (std::vector<std::uint32_t>{8}));
}

}  // namespace
}  // namespace hexproof
