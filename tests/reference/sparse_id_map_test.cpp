// SparseIdMap answers every lookup as the dense array it was built from, at word boundaries,
// when empty, full or with a few members.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "reference/common/sparse_id_map.h"
#include "reference/mesh/ids.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

// from_sorted (the ids with a value and their values) gives the map from_dense gives.
void expect_sorted_same_as_dense(const std::vector<std::uint32_t>& dense) {
  std::vector<std::uint32_t> ids, values;
  for (std::uint32_t i = 0; i < dense.size(); ++i) {
    if (dense[i] == kNone) continue;
    ids.push_back(i);
    values.push_back(dense[i]);
  }
  const SparseIdMap m = SparseIdMap::from_sorted(dense.size(), ids, values);
  ASSERT_EQ(m.size(), dense.size());
  EXPECT_EQ(m.count(), ids.size());
  for (std::size_t i = 0; i < dense.size(); ++i) EXPECT_EQ(m[i], dense[i]) << "id " << i << " of " << dense.size();
}

void expect_same_as_dense(const std::vector<std::uint32_t>& dense) {
  expect_sorted_same_as_dense(dense);
  const SparseIdMap m = SparseIdMap::from_dense(dense);
  ASSERT_EQ(m.size(), dense.size());
  std::size_t members = 0;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    EXPECT_EQ(m[i], dense[i]) << "id " << i << " of " << dense.size();
    EXPECT_EQ(m.contains(i), dense[i] != kNone) << "id " << i;
    members += dense[i] != kNone;
  }
  EXPECT_EQ(m.count(), members);
}

TEST(SparseIdMap, EmptyMap) {
  const SparseIdMap m = SparseIdMap::from_dense({});
  EXPECT_EQ(m.size(), 0u);
  EXPECT_EQ(m.count(), 0u);
}

TEST(SparseIdMap, HandPickedIdsAroundWordBoundaries) {
  std::vector<std::uint32_t> dense(200, kNone);
  dense[0] = 7;
  dense[63] = 1;
  dense[64] = 2;
  dense[127] = 0;
  dense[199] = 9;
  const SparseIdMap m = SparseIdMap::from_dense(dense);
  EXPECT_EQ(m[0], 7u);
  EXPECT_EQ(m[1], kNone);
  EXPECT_EQ(m[63], 1u);
  EXPECT_EQ(m[64], 2u);
  EXPECT_EQ(m[126], kNone);
  EXPECT_EQ(m[127], 0u);
  EXPECT_EQ(m[199], 9u);
  EXPECT_EQ(m.count(), 5u);
}

TEST(SparseIdMap, EveryIdAMember) {
  std::vector<std::uint32_t> dense(130);
  for (std::size_t i = 0; i < dense.size(); ++i) dense[i] = static_cast<std::uint32_t>(dense.size() - i);
  expect_same_as_dense(dense);
}

TEST(SparseIdMap, RandomMapsOfManySizesAndDensities) {
  std::mt19937 rng(15);
  for (std::size_t size : {1u, 63u, 64u, 65u, 128u, 129u, 1000u}) {
    for (double density : {0.0, 0.01, 0.3, 0.9, 1.0}) {
      std::bernoulli_distribution member(density);
      std::vector<std::uint32_t> dense(size, kNone);
      for (auto& v : dense) {
        if (member(rng)) v = static_cast<std::uint32_t>(rng() % 5000);
      }
      expect_same_as_dense(dense);
    }
  }
}

}  // namespace
}  // namespace hexproof
