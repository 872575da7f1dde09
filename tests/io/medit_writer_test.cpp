// Medit writer: layout and exact round trips, plain and .gz.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "round_trip_util.h"

namespace hexproof {
namespace {

using testing::kTargets;
using testing::round_trip;

TEST(MeditWriter, RoundTripsExactly) {
  testing::check_round_trips(kTargets[0]);
  testing::check_round_trips(kTargets[3]);
}

TEST(MeditWriter, MeditLayout) {
  const std::string text = write_mesh_bytes(testing::single_hex(), MeshFormat::kMedit, false);
  EXPECT_EQ(text.rfind("MeshVersionFormatted 2\nDimension 3\n\nVertices\n8\n0 0 0 0\n1 0 0 0\n", 0), 0u);
  EXPECT_NE(text.find("Hexahedra\n1\n1 2 3 4 5 6 7 8 0\n\nEnd\n"), std::string::npos);
}

}  // namespace
}  // namespace hexproof
