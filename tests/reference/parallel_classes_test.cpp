// parallel_classes: elements sharing a slot form one class (closed by transitivity), numbered
// by their smallest element; empty slots and elements in no slot get kNone.
#include <gtest/gtest.h>

#include <vector>

#include "reference/common/parallel_classes.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

constexpr std::uint32_t kNone = ParallelClasses::kNone;

using Slots = std::vector<std::vector<std::uint32_t>>;

ParallelClasses classes_of(std::size_t elements, const Slots& slots) {
  return parallel_classes(elements, slots.size(), [&](std::size_t s, auto emit) {
    for (std::uint32_t e : slots[s]) emit(e);
  });
}

std::vector<std::uint32_t> row(const Csr<std::uint32_t>& c, std::size_t i) { return {c[i].begin(), c[i].end()}; }

TEST(ParallelClasses, NothingAtAll) {
  const auto pc = classes_of(0, {});
  EXPECT_EQ(pc.class_count, 0u);
  EXPECT_TRUE(pc.class_of_element.empty());
  EXPECT_TRUE(pc.class_of_slot.empty());
  EXPECT_EQ(pc.class_slots.size(), 0u);
  EXPECT_EQ(pc.class_elements.size(), 0u);
}

TEST(ParallelClasses, OnlyEmptySlots) {
  const auto pc = classes_of(3, {{}, {}});
  EXPECT_EQ(pc.class_count, 0u);
  EXPECT_EQ(pc.class_of_element, (std::vector<std::uint32_t>{kNone, kNone, kNone}));
  EXPECT_EQ(pc.class_of_slot, (std::vector<std::uint32_t>{kNone, kNone}));
}

// Four cells with two groups each, slot = 2 * cell + group:
//   cell 0: {3, 1} {0, 2}    cell 1: {} {2, 4}    cell 2: {0} {4}    cell 3: {6} {}
// Classes: {0, 2, 4} through slots 1, 3, 4, 5 (both slots of cell 2: it crosses itself there),
// {1, 3} through slot 0, {6} through slot 6. Element 5 is in no slot.
TEST(ParallelClasses, TransitiveClassesNumberedBySmallestElement) {
  const auto pc = classes_of(7, {{3, 1}, {0, 2}, {}, {2, 4}, {0}, {4}, {6}, {}});
  EXPECT_EQ(pc.class_count, 3u);
  EXPECT_EQ(pc.class_of_element, (std::vector<std::uint32_t>{0, 1, 0, 1, 0, kNone, 2}));
  EXPECT_EQ(pc.class_of_slot, (std::vector<std::uint32_t>{1, 0, kNone, 0, 0, 0, 2, kNone}));
  ASSERT_EQ(pc.class_slots.size(), 3u);
  EXPECT_EQ(row(pc.class_slots, 0), (std::vector<std::uint32_t>{1, 3, 4, 5}));
  EXPECT_EQ(row(pc.class_slots, 1), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(row(pc.class_slots, 2), (std::vector<std::uint32_t>{6}));
  ASSERT_EQ(pc.class_elements.size(), 3u);
  EXPECT_EQ(row(pc.class_elements, 0), (std::vector<std::uint32_t>{0, 2, 4}));
  EXPECT_EQ(row(pc.class_elements, 1), (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(row(pc.class_elements, 2), (std::vector<std::uint32_t>{6}));
}

TEST(ParallelClasses, ClassVisitingACellThroughTwoSlotsCrossesItselfThere) {
  const auto pc = classes_of(7, {{3, 1}, {0, 2}, {}, {2, 4}, {0}, {4}, {6}, {}});
  // Cells met twice: consecutive slots of a class (increasing) in the same cell.
  auto cells_met_twice = [&](std::uint32_t c) {
    const auto slots = pc.class_slots[c];
    int twice = 0;
    for (std::size_t k = 1; k < slots.size(); ++k) twice += slots[k] / 2 == slots[k - 1] / 2;
    return twice;
  };
  EXPECT_EQ(cells_met_twice(0), 1);  // cell 2, through slots 4 and 5
  EXPECT_EQ(cells_met_twice(1), 0);
  EXPECT_EQ(cells_met_twice(2), 0);
}

TEST(ParallelClasses, ChainOfSlotsMergesIntoOneClass) {
  // {4, 3} {3, 2} {2, 1} {1, 0}: one class, found only through four unions, numbered 0.
  const auto pc = classes_of(5, {{4, 3}, {3, 2}, {2, 1}, {1, 0}});
  EXPECT_EQ(pc.class_count, 1u);
  EXPECT_EQ(pc.class_of_element, (std::vector<std::uint32_t>{0, 0, 0, 0, 0}));
  EXPECT_EQ(row(pc.class_slots, 0), (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(row(pc.class_elements, 0), (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
}

}  // namespace
}  // namespace hexproof
