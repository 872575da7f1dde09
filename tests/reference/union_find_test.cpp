// UnionFind: every class is represented by its smallest member, and dense ids follow the
// smallest member of each class, with non-members left out.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "reference/common/union_find.h"
#include "reference/mesh/ids.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

TEST(UnionFind, EmptySet) {
  UnionFind uf(0);
  EXPECT_EQ(uf.size(), 0u);
  std::vector<std::uint32_t> ids{5, 5};
  EXPECT_EQ(uf.dense_ids(ids, [](std::uint32_t) { return true; }), 0u);
  EXPECT_TRUE(ids.empty());
}

TEST(UnionFind, SingletonsAreTheirOwnRoots) {
  UnionFind uf(4);
  for (std::uint32_t i = 0; i < 4; ++i) EXPECT_EQ(uf.find(i), i);
  EXPECT_FALSE(uf.unite(2, 2));
}

TEST(UnionFind, RootIsTheSmallestMemberWhateverTheUnionOrder) {
  UnionFind uf(6);
  EXPECT_TRUE(uf.unite(3, 1));  // {1, 3}
  EXPECT_EQ(uf.find(3), 1u);
  EXPECT_FALSE(uf.unite(1, 3));
  EXPECT_TRUE(uf.unite(5, 4));  // {4, 5}
  EXPECT_EQ(uf.find(5), 4u);
  EXPECT_TRUE(uf.unite(5, 3));  // {1, 3, 4, 5}: joined through non-roots
  for (std::uint32_t x : {1u, 3u, 4u, 5u}) EXPECT_EQ(uf.find(x), 1u);
  EXPECT_TRUE(uf.unite(4, 0));  // 0 becomes the root of all five
  for (std::uint32_t x : {0u, 1u, 3u, 4u, 5u}) EXPECT_EQ(uf.find(x), 0u);
  EXPECT_EQ(uf.find(2), 2u);
  EXPECT_FALSE(uf.unite(5, 0));
}

TEST(UnionFind, ClassesCountsEveryJoinOnce) {
  UnionFind uf(5);
  EXPECT_EQ(uf.classes(), 5u);
  uf.unite(0, 1);
  uf.unite(1, 0);  // already one class
  uf.unite(3, 4);
  uf.unite(4, 1);  // {0, 1, 3, 4}, {2}
  EXPECT_EQ(uf.classes(), 2u);
}

TEST(UnionFind, ResetGivesSingletonsAgainWhateverTheSizeBefore) {
  UnionFind uf;
  EXPECT_EQ(uf.size(), 0u);
  EXPECT_EQ(uf.classes(), 0u);
  uf.reset(4);
  uf.unite(3, 2);
  uf.unite(1, 0);
  EXPECT_EQ(uf.classes(), 2u);
  uf.reset(3);  // smaller: the old joins are gone
  EXPECT_EQ(uf.size(), 3u);
  EXPECT_EQ(uf.classes(), 3u);
  for (std::uint32_t i = 0; i < 3; ++i) EXPECT_EQ(uf.find(i), i);
  uf.reset(6);  // larger
  EXPECT_EQ(uf.classes(), 6u);
  for (std::uint32_t i = 0; i < 6; ++i) EXPECT_EQ(uf.find(i), i);
}

TEST(UnionFind, DenseIdsFollowTheSmallestMember) {
  // Classes {0, 6}, {1}, {2, 5}, {3, 4}: numbered 0, 1, 2, 3 by 0, 1, 2, 3.
  UnionFind uf(7);
  uf.unite(5, 2);
  uf.unite(6, 0);
  uf.unite(4, 3);
  std::vector<std::uint32_t> ids;
  EXPECT_EQ(uf.dense_ids(ids, [](std::uint32_t) { return true; }), 4u);
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0, 1, 2, 3, 3, 2, 0}));
}

TEST(UnionFind, DenseIdsSkipNonMembers) {
  // Classes {0, 4}, {1, 3}, {2}, {5}; only even elements take part: {1, 3} has no member and
  // gets no id, {0, 4} is numbered by 0, {2} by 2.
  UnionFind uf(6);
  uf.unite(4, 0);
  uf.unite(1, 3);
  std::vector<std::uint32_t> ids;
  EXPECT_EQ(uf.dense_ids(ids, [](std::uint32_t x) { return x % 2 == 0; }), 2u);
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0, kNone, 1, kNone, 0, kNone}));
}

TEST(UnionFind, NonMemberRootGetsNoIdAndTheClassIsNumberedByItsSmallestMember) {
  // Classes {0, 5} and {1, 2}; 0 and 1 are not members. The members' classes are numbered by
  // their smallest members (2 then 5), and the roots 0 and 1, not members, stay kNone.
  UnionFind uf(6);
  uf.unite(5, 0);
  uf.unite(2, 1);
  std::vector<std::uint32_t> ids;
  EXPECT_EQ(uf.dense_ids(ids, [](std::uint32_t x) { return x >= 2; }), 4u);
  // Classes among members: {2} (from {1, 2}), {3}, {4}, {5} (from {0, 5}).
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{kNone, kNone, 0, 1, 2, 3}));
}

// take_dense_ids numbers like dense_ids, in place, when non-members are never united: random
// unions (with path halving on the way) over members, non-members left as singletons.
TEST(UnionFind, TakeDenseIdsEqualsDenseIds) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    std::uint32_t x = seed * 2654435761u;
    auto next = [&](std::uint32_t n) {
      x = x * 1664525u + 1013904223u;
      return (x >> 8) % n;
    };
    const std::uint32_t n = 50 + next(200);
    std::vector<std::uint8_t> member(n);
    for (auto& m : member) m = next(4) != 0;
    UnionFind a(n);
    for (std::uint32_t k = 0; k < n / 2; ++k) {
      const std::uint32_t i = next(n), j = next(n);
      if (member[i] && member[j]) a.unite(i, j);
      (void)a.find(next(n));
    }
    UnionFind b = a;
    auto is_member = [&](std::uint32_t i) { return member[i] != 0; };
    std::vector<std::uint32_t> want, got;
    const std::uint32_t count = a.dense_ids(want, is_member);
    EXPECT_EQ(b.take_dense_ids(got, is_member), count);
    EXPECT_EQ(got, want);
    EXPECT_EQ(b.size(), 0u);
  }
}

TEST(UnionFind, TakeDenseIdsRefusesANonMemberRootOfMembers) {
  UnionFind uf(3);
  uf.unite(0, 2);
  std::vector<std::uint32_t> ids;
  EXPECT_THROW(uf.take_dense_ids(ids, [](std::uint32_t i) { return i != 0; }), std::logic_error);
}

}  // namespace
}  // namespace hexproof
