// Legacy VTK .vtk reader: ASCII and BINARY, versions 2.0 to 5.1, voxels, skipped sections, and
// every error path.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "io_test_util.h"
#include "reference/io/binary_values.h"

namespace hexproof {
namespace {

using testing::expect_contains;
using testing::read_error;
using testing::read_text;

const std::string kCubePoints = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";

std::string ascii_cube(const std::string& version = "3.1", const std::string& type = "float",
                       const std::string& cells = "CELLS 1 9\n8 0 1 2 3 4 5 6 7\n", const std::string& types = "12",
                       const std::string& tail = "") {
  return "# vtk DataFile Version " + version + "\nsome title\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 " + type +
         "\n" + kCubePoints + cells + "CELL_TYPES 1\n" + types + "\n" + tail;
}

TEST(VtkLegacyReader, ReadsAsciiVersion2Double) {
  const ReadResult r = read_text("cube.vtk", ascii_cube("2.0", "double"));
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_EQ(r.info.format, MeshFormat::kVtkLegacy);
  EXPECT_EQ(r.info.format_detail, "vtk-legacy 2.0 ascii");
}

TEST(VtkLegacyReader, UpperCaseFloatCrlfTabsAndScientificNotation) {
  std::string text =
      "# vtk DataFile Version 3.1 \r\nfor LSEConsole\r\nASCII\r\nDATASET UNSTRUCTURED_GRID\r\n"
      "POINTS 8 FLOAT\r\n0.0e+00\t0\t0\r\n1E0\t0\t0\r\n1\t1.0e0\t0\r\n0\t1\t0\r\n0\t0\t1\r\n1\t0\t1\r\n"
      "1\t1\t1\r\n0\t1\t1\r\nCELLS 1 9\r\n8\t0\t1\t2\t3\t4\t5\t6\t7\r\nCELL_TYPES 1\r\n12\r\n";
  EXPECT_EQ(read_text("crlf.vtk", text).mesh, testing::single_hex());
}

TEST(VtkLegacyReader, VoxelsBecomeHexes) {
  // Voxel order: 0 1 3 2 / 4 5 7 6 in hex numbering.
  const ReadResult r = read_text("voxel.vtk", ascii_cube("3.0", "float", "CELLS 1 9\n8 0 1 3 2 4 5 7 6\n", "11"));
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_GT(testing::min_corner_jacobian(r.mesh, 0), 0);
}

TEST(VtkLegacyReader, SkipsFieldMetadataAndAttributeSections) {
  const std::string text =
      "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "FIELD FieldData 2\nTIME 1 1 double\n1.5\nMETADATA\nINFORMATION 0\n\nCYCLE 1 1 int\n3\n"
      "POINTS 8 float\n" +
      kCubePoints +
      "METADATA\nINFORMATION 2\nNAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 0 1.73205\n\n"
      "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n"
      "CELL_DATA 1\nSCALARS quality double 1\nLOOKUP_TABLE default\n0.5\n"
      "POINT_DATA 8\nVECTORS v float\n" +
      kCubePoints;
  const ReadResult r = read_text("sections.vtk", text);
  EXPECT_EQ(r.mesh, testing::single_hex());
  const std::vector<std::string> expected = {"FIELD FieldData (2 arrays)", "CELL_DATA (1) and what follows"};
  EXPECT_EQ(r.info.skipped, expected);
}

TEST(VtkLegacyReader, Version51OffsetsAndConnectivity) {
  const std::string cells =
      "CELLS 3 16\nOFFSETS vtktypeint64\n0 8 16\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n0 1 3 2 4 5 7 6\n";
  const ReadResult r = read_text(
      "v51.vtk", ascii_cube("5.1", "double", cells, "12 11")
                     .replace(ascii_cube("5.1", "double", cells, "12 11").find("CELL_TYPES 1"), 12, "CELL_TYPES 2"));
  ASSERT_EQ(r.mesh.hex_count(), 2u);
  EXPECT_EQ(r.mesh.hex_vertices, std::vector<std::uint32_t>({0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(r.info.format_detail, "vtk-legacy 5.1 ascii");
}

// A BINARY file: big-endian values after each keyword line.
struct BinaryVtk {
  std::string bytes;
  BinaryVtk& text(const std::string& s) {
    bytes += s;
    return *this;
  }
  BinaryVtk& f32(std::initializer_list<float> v) {
    for (float x : v) io::append_float(bytes, x, true);
    return *this;
  }
  BinaryVtk& f64(std::initializer_list<double> v) {
    for (double x : v) io::append_double(bytes, x, true);
    return *this;
  }
  BinaryVtk& i32(std::initializer_list<std::int64_t> v) {
    for (auto x : v) io::append_uint(bytes, static_cast<std::uint64_t>(x), 4, true);
    return *this;
  }
  BinaryVtk& i64(std::initializer_list<std::int64_t> v) {
    for (auto x : v) io::append_uint(bytes, static_cast<std::uint64_t>(x), 8, true);
    return *this;
  }
};

BinaryVtk binary_header(const std::string& version = "3.0") {
  BinaryVtk b;
  b.text("# vtk DataFile Version " + version + "\nbinary cube\nBINARY\nDATASET UNSTRUCTURED_GRID\n");
  return b;
}

TEST(VtkLegacyReader, ReadsBigEndianBinary) {
  BinaryVtk b = binary_header();
  b.text("POINTS 8 float\n").f32({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  b.text("\nCELLS 1 9\n").i32({8, 0, 1, 2, 3, 4, 5, 6, 7});
  b.text("\nCELL_TYPES 1\n").i32({12}).text("\nCELL_DATA 1\nSCALARS q int 1\nLOOKUP_TABLE default\n").i32({7});
  const ReadResult r = read_text("binary.vtk", b.bytes);
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_EQ(r.info.format_detail, "vtk-legacy 3.0 binary");
}

TEST(VtkLegacyReader, ReadsBinaryVersion51WithInt64Offsets) {
  BinaryVtk b = binary_header("5.1");
  b.text("POINTS 8 double\n").f64({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  b.text("\nMETADATA\nINFORMATION 0\n\n");
  b.text("CELLS 2 8\nOFFSETS vtktypeint64\n").i64({0, 8});
  b.text("\nCONNECTIVITY vtktypeint64\n").i64({0, 1, 2, 3, 4, 5, 6, 7});
  b.text("\nCELL_TYPES 1\n").i32({12}).text("\n");
  EXPECT_EQ(read_text("binary51.vtk", b.bytes).mesh, testing::single_hex());
}

TEST(VtkLegacyReader, BinaryPointsWhoseBytesLookLikeNewlines) {
  // 0x0a and 0x20 bytes inside binary data must not be taken as separators.
  BinaryVtk b = binary_header();
  const float odd = std::bit_cast<float>(0x0a200a20u);
  b.text("POINTS 8 float\n").f32({odd, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  b.text("\nCELLS 1 9\n").i32({8, 0, 1, 2, 3, 4, 5, 6, 7}).text("\nCELL_TYPES 1\n").i32({12});
  const ReadResult r = read_text("odd.vtk", b.bytes);
  EXPECT_EQ(r.mesh.coords[0], odd);
}

TEST(VtkLegacyReader, NonHexCellNamesTheCellAndItsType) {
  const std::string text = ascii_cube("3.1", "float", "CELLS 2 14\n8 0 1 2 3 4 5 6 7\n4 0 1 2 4\n", "12 10");
  std::string fixed = text;
  fixed.replace(fixed.find("CELL_TYPES 1"), 12, "CELL_TYPES 2");
  expect_contains(read_error("tet.vtk", fixed),
                  {"tet.vtk:18:", "cell 1 has VTK type 10 (tetra)", "only hexahedra (12) and voxels (11)"});
  BinaryVtk b = binary_header();
  b.text("POINTS 8 float\n").f32({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  b.text("\nCELLS 1 7\n").i32({6, 0, 1, 2, 3, 4, 5});
  const std::size_t types_at = b.bytes.size() + std::strlen("\nCELL_TYPES 1\n");
  b.text("\nCELL_TYPES 1\n").i32({13});
  expect_contains(read_error("wedge.vtk", b.bytes),
                  {"wedge.vtk: byte " + std::to_string(types_at) + ":", "cell 0 has VTK type 13 (wedge)"});
}

TEST(VtkLegacyReader, HexWithTheWrongPointCount) {
  const std::string text = ascii_cube("3.1", "float", "CELLS 1 7\n6 0 1 2 3 4 5\n");
  expect_contains(read_error("six.vtk", text),
                  {"six.vtk:15:", "cell 0 (VTK type 12, hexahedron) has 6 points, expected 8"});
}

TEST(VtkLegacyReader, IndexOutOfRange) {
  const std::string text = ascii_cube("3.1", "float", "CELLS 1 9\n8 0 1 2 3 4 5 6 8\n");
  expect_contains(read_error("range.vtk", text),
                  {"range.vtk:15:", "cell 0 references point 8 but the file has 8 points"});
  const std::string negative = ascii_cube("3.1", "float", "CELLS 1 9\n8 0 1 2 3 -4 5 6 7\n");
  expect_contains(read_error("negative.vtk", negative), {"negative.vtk:15:", "references point -4"});
}

TEST(VtkLegacyReader, TruncatedFiles) {
  const std::string text =
      "# vtk DataFile Version 3.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 2 float\n"
      "0.00000 0.00000 0.00000\n1.00000 0.0000";
  expect_contains(read_error("short.vtk", text),
                  {"short.vtk:7:", "unexpected end of file while reading point coordinate"});
  BinaryVtk b = binary_header();
  b.text("POINTS 8 float\n").f32({0, 0, 0, 1, 0, 0});
  expect_contains(read_error("short_binary.vtk", b.bytes),
                  {"short_binary.vtk: byte 87:", "24 values of 4 bytes do not fit in the 24 bytes left"});
}

TEST(VtkLegacyReader, MissingSections) {
  const std::string head = "# vtk DataFile Version 3.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  expect_contains(read_error("nopoints.vtk", head), {"nopoints.vtk:", "no POINTS section"});
  expect_contains(read_error("nocells.vtk", head + "POINTS 8 float\n" + kCubePoints),
                  {"nocells.vtk:", "no CELLS section"});
  expect_contains(read_error("notypes.vtk", head + "POINTS 8 float\n" + kCubePoints + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\n"),
                  {"notypes.vtk:", "no CELL_TYPES section"});
  expect_contains(read_error("nodataset.vtk", "# vtk DataFile Version 3.1\nt\nASCII\nPOINTS 8 float\n"),
                  {"nodataset.vtk:4:", "expected DATASET, found 'POINTS'"});
  expect_contains(read_error("early_data.vtk", head + "POINTS 8 float\n" + kCubePoints + "POINT_DATA 8\n"),
                  {"early_data.vtk:14:", "POINT_DATA before the POINTS, CELLS and CELL_TYPES"});
}

TEST(VtkLegacyReader, HeaderErrors) {
  expect_contains(read_error("xml.vtk", "<?xml version=\"1.0\"?>\n<VTKFile>"),
                  {"xml.vtk:1:", "not a legacy VTK file", "# vtk DataFile Version"});
  expect_contains(read_error("v9.vtk", "# vtk DataFile Version 9.0\nt\nASCII\n"),
                  {"v9.vtk:1:", "unsupported legacy VTK version '9.0'"});
  expect_contains(read_error("encoding.vtk", "# vtk DataFile Version 3.0\nt\nUTF8\n"),
                  {"encoding.vtk:3:", "expected ASCII or BINARY on line 3, found 'UTF8'"});
  expect_contains(read_error("poly.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"),
                  {"poly.vtk:4:", "DATASET 'POLYDATA' is not supported"});
  expect_contains(read_error("empty.vtk", ""), {"empty.vtk:1:", "not a legacy VTK file"});
}

TEST(VtkLegacyReader, NonNumericAndNegativeTokens) {
  std::string words = ascii_cube();
  words.replace(words.find("1 1 0"), 5, "1 x 0");
  expect_contains(read_error("words.vtk", words),
                  {"words.vtk:8:", "expected a number for point coordinate, found 'x'"});
  std::string count = ascii_cube();
  count.replace(count.find("POINTS 8"), 8, "POINTS -8");
  expect_contains(read_error("negcount.vtk", count), {"negcount.vtk:5:", "negative POINTS count -8"});
  std::string type = ascii_cube();
  type.replace(type.find("POINTS 8 float"), 14, "POINTS 8 quaternion");
  expect_contains(read_error("type.vtk", type), {"type.vtk:5:", "unsupported data type 'quaternion' for POINTS"});
  std::string keyword = ascii_cube("3.1", "float", "CELLS 1 9\n8 0 1 2 3 4 5 6 7\n", "12", "LINES 1 3\n2 0 1\n");
  expect_contains(read_error("keyword.vtk", keyword), {"keyword.vtk:18:", "unexpected keyword 'LINES'"});
}

TEST(VtkLegacyReader, HugeCountsAreRefusedBeforeAllocating) {
  std::string huge = ascii_cube();
  huge.replace(huge.find("POINTS 8"), 8, "POINTS 1000000000");
  expect_contains(read_error("huge.vtk", huge), {"huge.vtk:5:", "3000000000 values do not fit", "bytes left"});
  std::string cells = ascii_cube("3.1", "float", "CELLS 100000000 900000000\n8 0 1 2 3 4 5 6 7\n");
  expect_contains(read_error("huge_cells.vtk", cells), {"huge_cells.vtk:14:", "900000000 values do not fit"});
  std::string too_many = ascii_cube("3.1", "float", "CELLS 1000000000000 9000000\n");
  expect_contains(read_error("too_many.vtk", too_many), {"too_many.vtk:14:", "more than hexproof's limit"});
  BinaryVtk b = binary_header();
  b.text("POINTS 4000000000 double\n").f64({0, 0, 0});
  expect_contains(read_error("huge_binary.vtk", b.bytes), {"huge_binary.vtk: byte", "do not fit"});
}

TEST(VtkLegacyReader, InconsistentCellCounts) {
  std::string text = ascii_cube("3.1", "float", "CELLS 1 10\n8 0 1 2 3 4 5 6 7 0\n");
  expect_contains(read_error("size.vtk", text), {"size.vtk:14:", "CELLS declares 10 integers but its 1 cells hold 9"});
  std::string types = ascii_cube();
  types.replace(types.find("CELL_TYPES 1\n12"), 15, "CELL_TYPES 2\n12 12");
  expect_contains(read_error("types.vtk", types), {"types.vtk:14:", "CELLS has 1 cells but CELL_TYPES has 2"});
  std::string claims = ascii_cube("3.1", "float", "CELLS 1 9\n80 0 1 2 3 4 5 6 7\n");
  expect_contains(read_error("claims.vtk", claims), {"claims.vtk:15:", "cell 0 claims 80 points"});
  const std::string offsets = "CELLS 2 8\nOFFSETS vtktypeint64\n0 9\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\n";
  expect_contains(read_error("offsets.vtk", ascii_cube("5.1", "float", offsets)),
                  {"offsets.vtk:16:", "OFFSETS entry 1 is 9, expected a value from 0 to 8"});
}

TEST(VtkLegacyReader, NanCoordinatesAreRefused) {
  std::string text = ascii_cube();
  text.replace(text.find("1 1 0"), 5, "1 NaN 0");
  expect_contains(read_error("nan.vtk", text), {"nan.vtk:8:", "not finite"});
  BinaryVtk b = binary_header();
  b.text("POINTS 8 double\n").f64({0, 0, 0, 1, 0, 0, std::nan(""), 1, 0});
  b.f64({0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  expect_contains(read_error("nan_binary.vtk", b.bytes),
                  {"nan_binary.vtk: byte " + std::to_string(88 + 6 * 8) + ":", "not finite"});
}

// Fuzzer finding: more cells declared than the CELLS size holds read past the binary block.
TEST(VtkLegacyReader, MoreCellsThanTheCellsSizeHolds) {
  BinaryVtk b = binary_header();
  b.text("POINTS 8 float\n").f32({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1});
  b.text("\nCELLS 2 9\n").i32({8, 0, 1, 2, 3, 4, 5, 6, 7}).text("\nCELL_TYPES 1\n").i32({12}).text("\n");
  testing::expect_contains(
      read_error("cells_binary.vtk", b.bytes),
      {"cells_binary.vtk: byte 184:", "CELLS declares 2 cells but its 9 integers end after cell 0"});
  const std::string text = ascii_cube("3.1", "float", "CELLS 2 9\n8 0 1 2 3 4 5 6 7\n");
  expect_contains(read_error("cells_ascii.vtk", text),
                  {"cells_ascii.vtk:14:", "CELLS declares 2 cells but its 9 integers"});
}

}  // namespace
}  // namespace hexproof
