// Legacy VTK writer: binary big-endian 4.2 layout, FIELD arrays, exact round trips.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "round_trip_util.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::kTargets;
using testing::round_trip;

TEST(VtkWriter, RoundTripsExactly) {
  testing::check_round_trips(kTargets[1]);
  testing::check_round_trips(kTargets[4]);
}

TEST(VtkWriter, VtkLayoutIsBinaryBigEndian42) {
  const std::string bytes = write_mesh_bytes(testing::single_hex(), MeshFormat::kVtkLegacy, false);
  EXPECT_EQ(
      bytes.rfind(
          "# vtk DataFile Version 4.2\nwritten by hexproof\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n", 0),
      0u);
  const auto cells = bytes.find("\nCELLS 1 9\n");
  ASSERT_NE(cells, std::string::npos);
  // The first entry is the point count 8 as a big-endian int32.
  EXPECT_EQ(bytes.substr(cells + 11, 4), std::string("\0\0\0\x08", 4));
  EXPECT_NE(bytes.find("\nCELL_TYPES 1\n"), std::string::npos);
  EXPECT_EQ(bytes.find("POINT_DATA"), std::string::npos);
}

TEST(VtkWriter, FieldsAreWrittenAndSkippedOnReading) {
  const HexMesh m = make_grid(2, 2, 1);
  MeshFields fields;
  fields.point_data.push_back({"height", 1, std::vector<double>(m.vertex_count(), 1.5)});
  fields.point_data.push_back({"normal", 3, std::vector<double>(3 * m.vertex_count(), -2.0)});
  fields.cell_data.push_back({"scaled jacobian", 1, std::vector<double>(m.hex_count(), 1.0)});
  fields.cell_ints.push_back({"component", 1, {0, 1, 2, 3}});
  fields.cell_ints.push_back({"big", 1, {0, 1, std::int64_t{1} << 40, -(std::int64_t{1} << 40)}});
  fields.point_ints.push_back({"", 2, std::vector<std::int64_t>(2 * m.vertex_count(), 7)});
  {
    const ReadResult r = round_trip(m, kTargets[1], "fields", fields);
    EXPECT_EQ(r.mesh, m);
    ASSERT_EQ(r.info.skipped.size(), 1u);
    EXPECT_EQ(r.info.skipped[0], "POINT_DATA (18) and what follows");
    const std::string bytes = write_mesh_bytes(m, MeshFormat::kVtkLegacy, false, fields);
    EXPECT_NE(bytes.find("\nPOINT_DATA 18\nFIELD FieldData 3\nheight 1 18 double\n"), std::string::npos);
    EXPECT_NE(bytes.find("\nnormal 3 18 double\n"), std::string::npos);
    EXPECT_NE(bytes.find("\nunnamed 2 18 int\n"), std::string::npos);
    EXPECT_NE(bytes.find("\nCELL_DATA 4\nFIELD FieldData 3\nscaled_jacobian 1 4 double\n"), std::string::npos);
    EXPECT_NE(bytes.find("\ncomponent 1 4 int\n"), std::string::npos);
    EXPECT_NE(bytes.find("\nbig 1 4 long\n"), std::string::npos);
  }
}

}  // namespace
}  // namespace hexproof
