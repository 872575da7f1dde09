// The reference/common routines no stage test reaches on its own: Buffer's allocator (small
// and huge blocks keep their values), StepProgress, the 3-vector helpers' edge cases and
// CellComplexView::each_side_element with and without a side list.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "reference/common/buffer.h"
#include "reference/common/cell_complex_view.h"
#include "reference/common/csr.h"
#include "reference/common/huge_pages.h"
#include "reference/common/step_progress.h"
#include "reference/common/vec3.h"

namespace hexproof::detail {
namespace {

TEST(Buffer, SmallAndHugeBlocksKeepTheirValuesWhenGrown) {
  // 8-byte elements: 1000 stay on the ordinary allocator, 2^20 (8 MiB) take the huge-page path.
  for (const std::size_t n : {std::size_t{1000}, std::size_t{1} << 20}) {
    Buffer<std::uint64_t> b;
    b.resize(n);
    for (std::size_t i = 0; i < n; ++i) b[i] = i * 7;
    b.resize(n + n / 2);  // reallocates: the first n must be copied over
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(b[i], i * 7) << "n " << n << " at " << i;
    b.push_back(5);
    EXPECT_EQ(b.back(), 5u);
  }
}

TEST(HugePages, OnlyWholePagesInsideTheBlockAreAdvised) {
  constexpr std::size_t page = kHugePageBytes;
  EXPECT_FALSE(wants_huge_pages(2 * page - 1));
  EXPECT_TRUE(wants_huge_pages(2 * page));
  // Aligned: every whole page from the start; the tail past the last whole page is left.
  EXPECT_EQ(huge_page_span(4 * page, 2 * page + 5).skip, 0u);
  EXPECT_EQ(huge_page_span(4 * page, 2 * page + 5).length, 2 * page);
  // 16 bytes past a boundary (malloc's header): the first partial page is skipped.
  const HugePageSpan s = huge_page_span(4 * page + 16, 3 * page);
  EXPECT_EQ(s.skip, page - 16);
  EXPECT_EQ(s.length, 2 * page);
  // A block that ends before the next boundary, or holds no whole page after it.
  EXPECT_EQ(huge_page_span(page + 16, page - 32).length, 0u);
  EXPECT_EQ(huge_page_span(page + 16, page + 100).length, 0u);
  // Advising is only a hint: a block of any size and place is accepted.
  std::vector<char> block(3 * page);
  advise_huge_pages(block.data() + 1, block.size() - 1);
  advise_huge_pages(block.data(), 10);
}

TEST(StepProgress, ReportsEachStepAndIsSilentWithoutASink) {
  StepProgress none;
  none.done(0.5);  // no sink: nothing to call
  std::vector<double> seen;
  const StepProgress watched{[&](double f) { seen.push_back(f); }};
  watched.done(0.25);
  watched.done(1.0);
  EXPECT_EQ(seen, (std::vector<double>{0.25, 1.0}));
}

TEST(Vec3, AnglesUnitsAndDegenerateVectors) {
  using namespace vec3;
  EXPECT_NEAR(angle_deg({1, 0, 0}, {0, 2, 0}), 90.0, 1e-12);
  EXPECT_NEAR(angle_deg({1, 0, 0}, {-3, 0, 0}), 180.0, 1e-12);
  // Parallel vectors: the cosine may round past 1, which the clamp keeps from giving NaN; acos
  // near 1 turns the last bit into about 1e-6 degrees.
  for (const Vec& v : {Vec{1, 1, 0}, Vec{0.1, 0.2, 0.7}, Vec{2, 3, 5}}) {  // the last two round past 1
    const double a = angle_deg(v, 3.0 * v);
    EXPECT_FALSE(std::isnan(a));
    EXPECT_NEAR(a, 0.0, 1e-5);
  }
  EXPECT_EQ(angle_deg({0, 0, 0}, {1, 0, 0}), -1.0);
  EXPECT_EQ(angle_deg({std::numeric_limits<double>::infinity(), 0, 0}, {1, 0, 0}), -1.0);
  EXPECT_EQ(angle_deg({std::nan(""), 0, 0}, {1, 0, 0}), -1.0);
  EXPECT_EQ(unit({0, 0, 0}), (Vec{0, 0, 0}));
  const Vec u = unit({3, 0, 4});
  EXPECT_NEAR(u[0], 0.6, 1e-15);
  EXPECT_NEAR(u[2], 0.8, 1e-15);
  EXPECT_EQ(cross({1, 0, 0}, {0, 1, 0}), (Vec{0, 0, 1}));
  EXPECT_EQ(sub({3, 2, 1}, {1, 1, 1}), (Vec{2, 1, 0}));
  EXPECT_EQ(at({0, 1, 2, 3, 4, 5}, 1), (Vec{3, 4, 5}));
}

TEST(CellComplexView, SideElementsComeFromTheListOrAreTheSideItself) {
  Csr<std::uint32_t> none;
  Csr<std::uint32_t> side_elements;
  for (std::uint32_t e : {4u, 9u}) side_elements.push_row_item(e);
  side_elements.close_row();
  side_elements.close_row();  // side 1: no element
  const std::vector<std::array<std::uint32_t, 2>> side_cells = {{0, CellComplexView::kOutside}, {0, 0}};
  const CellComplexView with_list{1, 10, 2, none, none, std::cref(side_elements), side_cells};
  const CellComplexView sides_are_elements{1, 2, 2, none, none, std::nullopt, side_cells};
  std::vector<std::uint32_t> got;
  with_list.each_side_element(0, [&](std::uint32_t e) { got.push_back(e); });
  EXPECT_EQ(got, (std::vector<std::uint32_t>{4, 9}));
  got.clear();
  with_list.each_side_element(1, [&](std::uint32_t e) { got.push_back(e); });
  EXPECT_TRUE(got.empty());
  sides_are_elements.each_side_element(1, [&](std::uint32_t e) { got.push_back(e); });
  EXPECT_EQ(got, (std::vector<std::uint32_t>{1}));
}

}  // namespace
}  // namespace hexproof::detail
