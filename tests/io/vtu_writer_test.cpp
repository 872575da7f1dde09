// VTU writer: inline base64 layout, PointData / CellData arrays, exact round trips.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "round_trip_util.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::kTargets;
using testing::round_trip;

TEST(VtuWriter, RoundTripsExactly) {
  testing::check_round_trips(kTargets[2]);
  testing::check_round_trips(kTargets[5]);
}

TEST(VtuWriter, Layout) {
  const std::string text = write_mesh_bytes(testing::single_hex(), MeshFormat::kVtu, false);
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n",
                       0),
            0u);
  EXPECT_NE(text.find("<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"binary\">"),
            std::string::npos);
  EXPECT_NE(text.find("<DataArray type=\"UInt8\" Name=\"types\" NumberOfComponents=\"1\" format=\"binary\">"),
            std::string::npos);
  EXPECT_EQ(read_mesh_bytes(text, "layout.vtu", MeshFormat::kVtu).info.format_detail, "vtu 1.0 binary UInt64");
}

TEST(VtuWriter, FieldsAreWrittenAndSkippedOnReading) {
  const HexMesh m = make_grid(2, 2, 1);
  MeshFields fields;
  fields.point_data.push_back({"height", 1, std::vector<double>(m.vertex_count(), 1.5)});
  fields.point_data.push_back({"normal", 3, std::vector<double>(3 * m.vertex_count(), -2.0)});
  fields.cell_data.push_back({"scaled jacobian", 1, std::vector<double>(m.hex_count(), 1.0)});
  fields.cell_ints.push_back({"component", 1, {0, 1, 2, 3}});
  fields.cell_ints.push_back({"big", 1, {0, 1, std::int64_t{1} << 40, -(std::int64_t{1} << 40)}});
  fields.point_ints.push_back({"", 2, std::vector<std::int64_t>(2 * m.vertex_count(), 7)});
  {
    const ReadResult r = round_trip(m, kTargets[2], "fields", fields);
    EXPECT_EQ(r.mesh, m);
    const std::vector<std::string> expected = {"PointData array 'height'",   "PointData array 'normal'",
                                               "PointData array 'unnamed'",  "CellData array 'scaled_jacobian'",
                                               "CellData array 'component'", "CellData array 'big'"};
    EXPECT_EQ(r.info.skipped, expected);
  }
}

}  // namespace
}  // namespace hexproof
