// Strong ids and their ranges: an id range yields exactly first..last-1 in order, as ids of
// its own type; a default id is kNone; an empty or reversed range yields nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <ranges>
#include <type_traits>
#include <vector>

#include "reference/mesh/ids.h"

namespace hexproof {
namespace {

static_assert(std::ranges::forward_range<IdRange<FaceId>>);
static_assert(std::ranges::view<IdRange<FaceId>>);
static_assert(std::is_same_v<std::ranges::range_value_t<IdRange<SheetId>>, SheetId>);
static_assert(!std::is_convertible_v<ComponentId, PatchId>, "id spaces do not mix");
static_assert(!std::is_convertible_v<std::uint32_t, LinkId>, "a raw integer is not an id");

TEST(StrongId, DefaultIsTheOneNoneValue) {
  EXPECT_EQ(ComponentId().value, kNone);
  EXPECT_FALSE(ChordId().valid());
  EXPECT_TRUE(ChordId(0).valid());
  EXPECT_EQ(CurveId::invalid(), CurveId(kNone));
}

TEST(IdRange, YieldsEveryIdOnceInIncreasingOrder) {
  std::vector<std::uint32_t> seen;
  for (EdgeId e : id_range<EdgeId>(5)) seen.push_back(e.value);
  EXPECT_EQ(seen, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(id_range<EdgeId>(5).size(), 5u);
}

TEST(IdRange, StartsAtItsFirstId) {
  std::vector<std::uint32_t> seen;
  for (PatchId p : IdRange<PatchId>(3, 6)) seen.push_back(p.value);
  EXPECT_EQ(seen, (std::vector<std::uint32_t>{3, 4, 5}));
}

TEST(IdRange, EmptyAndReversedRangesYieldNothing) {
  EXPECT_TRUE(id_range<HexId>(0).empty());
  EXPECT_EQ(std::ranges::distance(id_range<HexId>(0)), 0);
  EXPECT_TRUE((IdRange<HexId>(7, 2).empty()));
  EXPECT_EQ((IdRange<HexId>(7, 2).size()), 0u);
}

TEST(IdRange, WorksWithRangeAlgorithms) {
  const auto r = id_range<VertexId>(10);
  EXPECT_EQ(std::ranges::count_if(r, [](VertexId v) { return v.value % 3 == 0; }), 4);  // 0 3 6 9
  EXPECT_EQ(*std::ranges::find(r, VertexId(7)), VertexId(7));
  EXPECT_EQ(std::ranges::find(r, VertexId(10)), r.end());
  auto it = r.begin();
  EXPECT_EQ(*it++, VertexId(0));
  EXPECT_EQ(*it, VertexId(1));
}

static_assert(std::ranges::random_access_range<IdSpan<LinkId>>);
static_assert(std::ranges::sized_range<IdSpan<LinkId>>);

TEST(IdSpan, ReadsRawIdsAsIdsOfItsKind) {
  const std::vector<std::uint32_t> raw{4, 9, 2};
  const IdSpan<LinkId> links(raw);
  ASSERT_EQ(links.size(), 3u);
  EXPECT_EQ(links[1], LinkId(9));
  EXPECT_EQ(links.front(), LinkId(4));
  EXPECT_EQ(links.back(), LinkId(2));
  std::vector<LinkId> seen(links.begin(), links.end());
  EXPECT_EQ(seen, (std::vector<LinkId>{LinkId(4), LinkId(9), LinkId(2)}));
  EXPECT_EQ(links.raw().data(), raw.data());
  EXPECT_EQ(links.end() - links.begin(), 3);
}

TEST(IdSpan, SupportsSortedSearchAndEmptyRows) {
  const std::vector<std::uint32_t> raw{1, 3, 8};
  const IdSpan<PatchId> patches(raw);
  EXPECT_TRUE(std::binary_search(patches.begin(), patches.end(), PatchId(3)));
  EXPECT_FALSE(std::binary_search(patches.begin(), patches.end(), PatchId(4)));
  EXPECT_TRUE(IdSpan<PatchId>().empty());
  EXPECT_EQ(std::ranges::distance(IdSpan<PatchId>()), 0);
}

}  // namespace
}  // namespace hexproof
