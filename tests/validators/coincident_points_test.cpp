#include "validators/coincident_points.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

using namespace hexproof::validators;

namespace hexproof::validators {
namespace {

// The plain definition: a candidate is flagged when another candidate has exactly its point.
std::vector<std::uint8_t> flags_by_all_pairs(const std::vector<double>& c, const std::vector<std::uint8_t>& cand) {
  const std::size_t n = c.size() / 3;
  std::vector<std::uint8_t> out(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || cand[i] == 0 || cand[j] == 0) continue;
      if (c[3 * i] == c[3 * j] && c[3 * i + 1] == c[3 * j + 1] && c[3 * i + 2] == c[3 * j + 2]) out[i] = 1;
    }
  }
  return out;
}

TEST(CoincidentPoints, NegativeZeroIsZeroAndNonCandidatesAreIgnored) {
  const std::vector<double> c = {0, 0, 0, -0.0, 0, 0, 1, 2, 3, 1, 2, 3, 1, 2, 3.5};
  const std::vector<std::uint8_t> cand = {1, 1, 1, 0, 1};
  EXPECT_EQ(coincident_point_flags(c, cand), (std::vector<std::uint8_t>{1, 1, 0, 0, 0}));
}

// Forty copies of one point: one bucket larger than the pairwise limit, so it is sorted.
TEST(CoincidentPoints, ALargeBucketIsSortedAndFlaggedWhole) {
  std::vector<double> c;
  for (int i = 0; i < 40; ++i) c.insert(c.end(), {0.5, -2.0, 7.0});
  c.insert(c.end(), {0.5, -2.0, 7.25});
  const std::vector<std::uint8_t> cand(41, 1);
  std::vector<std::uint8_t> want(41, 1);
  want[40] = 0;
  EXPECT_EQ(coincident_point_flags(c, cand), want);
}

TEST(CoincidentPoints, EmptyInputHasNoFlags) { EXPECT_TRUE(coincident_point_flags({}, {}).empty()); }

// Points on a small lattice (so that many coincide), with and without a candidate mark.
RC_GTEST_PROP(CoincidentPoints, AgreesWithAllPairs, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(0, 120);
  std::vector<double> c;
  std::vector<std::uint8_t> cand;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) c.push_back(*rc::gen::element(-0.0, 0.0, 1.0, -1.5));
    cand.push_back(*rc::gen::element<std::uint8_t>(0, 1, 1));
  }
  RC_ASSERT(coincident_point_flags(c, cand) == flags_by_all_pairs(c, cand));
}

}  // namespace
}  // namespace hexproof::validators
