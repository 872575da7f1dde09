// VTK XML .vtu reader: ascii, inline base64, appended raw and base64 data, UInt32 and UInt64
// headers, both byte orders, zlib blocks, and every error path.
#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.h"
#include "reference/io/base64.h"
#include "reference/io/binary_values.h"
#include "reference/io/gzip.h"

namespace hexproof {
namespace {

using testing::expect_contains;
using testing::parse_error_of;
using testing::read_error;
using testing::read_text;

enum class Layout { kAscii, kInlineOneStream, kInlineSeparate, kAppendedRaw, kAppendedBase64 };

struct VtuOptions {
  Layout layout = Layout::kAscii;
  bool uint64_header = false;
  bool big_endian = false;
  bool zlib = false;
  std::size_t zlib_block = 44;  // small, so arrays span several blocks, and not a multiple of 8: values straddle blocks
  bool voxels = false;
  std::string points_type = "Float64", ids_type = "Int64";
  std::string extra_piece_content;  // e.g. PointData
};

// An independent little .vtu writer covering the layouts VTK and meshio produce.
class VtuBuilder {
 public:
  explicit VtuBuilder(VtuOptions o) : o_(std::move(o)) {}

  std::string build(const HexMesh& m) {
    std::string points, conn, offsets, types;
    for (double c : m.coords) put(points, o_.points_type, c);
    static constexpr int kHexToVoxel[8] = {0, 1, 3, 2, 4, 5, 7, 6};
    for (std::size_t h = 0; h < m.hex_count(); ++h) {
      for (int k = 0; k < 8; ++k) put(conn, o_.ids_type, m.hex_vertices[8 * h + (o_.voxels ? kHexToVoxel[k] : k)]);
      put(offsets, o_.ids_type, static_cast<double>(8 * (h + 1)));
      put(types, "UInt8", o_.voxels ? 11 : 12);
    }
    std::string xml = "<?xml version=\"1.0\"?>\n<!-- test file -->\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"";
    xml += o_.big_endian ? " byte_order=\"BigEndian\"" : " byte_order=\"LittleEndian\"";
    xml += o_.uint64_header ? " header_type=\"UInt64\"" : "";
    xml += o_.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "";
    xml += ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(m.vertex_count()) +
           "\" NumberOfCells=\"" + std::to_string(m.hex_count()) + "\">\n" + o_.extra_piece_content;
    xml += "<Points>\n" + array(o_.points_type, "Points", 3, points, m.coords.size()) + "</Points>\n<Cells>\n";
    xml += array(o_.ids_type, "connectivity", 1, conn, m.hex_vertices.size());
    xml += array(o_.ids_type, "offsets", 1, offsets, m.hex_count());
    xml += array("UInt8", "types", 1, types, m.hex_count());
    xml += "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
    if (o_.layout == Layout::kAppendedRaw)
      xml += "<AppendedData encoding=\"raw\">\n_" + appended_ + "\n</AppendedData>\n";
    if (o_.layout == Layout::kAppendedBase64) {
      xml += "<AppendedData encoding=\"base64\">\n   _" + appended_ + "\n</AppendedData>\n";
    }
    return xml + "</VTKFile>\n";
  }

 private:
  void put(std::string& out, const std::string& type, double v) {
    if (o_.layout == Layout::kAscii) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.17g ", v);
      out += buffer;
      return;
    }
    if (type == "Float64") io::append_double(out, v, o_.big_endian);
    if (type == "Float32") io::append_float(out, static_cast<float>(v), o_.big_endian);
    if (type == "Int64" || type == "UInt64") io::append_uint(out, static_cast<std::uint64_t>(v), 8, o_.big_endian);
    if (type == "Int32" || type == "UInt32") io::append_uint(out, static_cast<std::uint64_t>(v), 4, o_.big_endian);
    if (type == "UInt8") io::append_uint(out, static_cast<std::uint64_t>(v), 1, o_.big_endian);
  }
  void header_value(std::string& out, std::uint64_t v) {
    io::append_uint(out, v, o_.uint64_header ? 8 : 4, o_.big_endian);
  }

  std::string array(const std::string& type, const std::string& name, int components, const std::string& data,
                    std::size_t) {
    std::string tag = "<DataArray type=\"" + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
                      std::to_string(components) + "\"";
    if (o_.layout == Layout::kAscii) return tag + " format=\"ascii\">\n" + data + "\n</DataArray>\n";
    std::string header, body;
    if (o_.zlib) {
      std::vector<std::string> blocks;
      for (std::size_t at = 0; at < data.size(); at += o_.zlib_block) {
        blocks.push_back(io::zlib_compress(data.substr(at, o_.zlib_block)));
      }
      header_value(header, blocks.size());
      header_value(header, o_.zlib_block);
      header_value(header, data.size() % o_.zlib_block);
      for (const auto& b : blocks) header_value(header, b.size());
      for (const auto& b : blocks) body += b;
    } else {
      header_value(header, data.size());
      body = data;
    }
    std::string encoded;
    switch (o_.layout) {
      case Layout::kInlineOneStream:
        encoded = o_.zlib ? io::base64_encode(header) + io::base64_encode(body) : io::base64_encode(header + body);
        return tag + " format=\"binary\">\n  " + encoded + "\n</DataArray>\n";
      case Layout::kInlineSeparate:
        return tag + " format=\"binary\">\n  " + io::base64_encode(header) + io::base64_encode(body) +
               "\n</DataArray>\n";
      case Layout::kAppendedRaw:
      case Layout::kAppendedBase64: {
        tag += " format=\"appended\" offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
        appended_ +=
            o_.layout == Layout::kAppendedRaw ? header + body : io::base64_encode(header) + io::base64_encode(body);
        return tag;
      }
      case Layout::kAscii:
        break;
    }
    return {};
  }

  VtuOptions o_;
  std::string appended_;
};

std::string vtu(const HexMesh& m, const VtuOptions& o = {}) { return VtuBuilder(o).build(m); }

// Line of the first occurrence of `what` in text.
std::string line_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  return std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

TEST(VtuReader, ReadsEveryLayoutHeaderByteOrderAndCompression) {
  const HexMesh ring = testing::hex_ring(5);
  for (Layout layout : {Layout::kAscii, Layout::kInlineOneStream, Layout::kInlineSeparate, Layout::kAppendedRaw,
                        Layout::kAppendedBase64}) {
    for (int flags = 0; flags < 8; ++flags) {
      VtuOptions o;
      o.layout = layout;
      o.uint64_header = flags & 1;
      o.big_endian = flags & 2;
      o.zlib = (flags & 4) && layout != Layout::kAscii;
      SCOPED_TRACE(::testing::Message() << "layout " << static_cast<int>(layout) << " flags " << flags);
      const ReadResult r = read_text("ring.vtu", vtu(ring, o));
      EXPECT_EQ(r.mesh, ring);
      EXPECT_EQ(r.info.format, MeshFormat::kVtu);
    }
  }
}

TEST(VtuReader, FormatDetail) {
  VtuOptions o;
  o.layout = Layout::kAppendedRaw;
  o.uint64_header = true;
  o.zlib = true;
  EXPECT_EQ(read_text("detail.vtu", vtu(testing::single_hex(), o)).info.format_detail,
            "vtu 1.0 appended-raw zlib UInt64");
  EXPECT_EQ(read_text("detail2.vtu", vtu(testing::single_hex())).info.format_detail, "vtu 1.0 ascii UInt32");
}

TEST(VtuReader, OtherIntegerAndFloatTypes) {
  for (Layout layout : {Layout::kAscii, Layout::kInlineOneStream}) {
    VtuOptions o;
    o.layout = layout;
    o.points_type = "Float32";
    o.ids_type = "Int32";
    EXPECT_EQ(read_text("types.vtu", vtu(testing::single_hex(), o)).mesh, testing::single_hex());
    o.ids_type = "UInt32";
    EXPECT_EQ(read_text("types2.vtu", vtu(testing::single_hex(), o)).mesh, testing::single_hex());
  }
}

TEST(VtuReader, VoxelsBecomeHexes) {
  VtuOptions o;
  o.voxels = true;
  const ReadResult r = read_text("voxel.vtu", vtu(testing::single_hex(), o));
  EXPECT_EQ(r.mesh, testing::single_hex());
}

TEST(VtuReader, SkipsDataArraysAndInformationKeys) {
  VtuOptions o;
  o.extra_piece_content =
      "<PointData Scalars=\"q\">\n<DataArray type=\"Float64\" Name=\"q\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n"
      "</PointData>\n<CellData>\n<DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n"
      "<InformationKey name=\"L2\" location=\"vtkDataArray\" length=\"2\">\n<Value index=\"0\">1</Value>\n"
      "</InformationKey>\n0\n</DataArray>\n</CellData>\n<FieldData><DataArray type=\"Int8\" Name=\"f\"/></FieldData>\n";
  const ReadResult r = read_text("data.vtu", vtu(testing::single_hex(), o));
  EXPECT_EQ(r.mesh, testing::single_hex());
  const std::vector<std::string> expected = {"PointData array 'q'", "CellData array 'id'", "FieldData array 'f'"};
  EXPECT_EQ(r.info.skipped, expected);
}

TEST(VtuReader, InformationKeyInsideThePointsArray) {
  std::string text = vtu(testing::single_hex());
  const std::string marker = "NumberOfComponents=\"3\" format=\"ascii\">\n";
  const auto at = text.find(marker);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + marker.size(),
              "<InformationKey name=\"L2_NORM_RANGE\" location=\"vtkDataArray\" length=\"2\">"
              "<Value index=\"0\">0</Value><Value index=\"1\">1.7</Value></InformationKey>\n");
  EXPECT_EQ(read_text("info.vtu", text).mesh, testing::single_hex());
}

TEST(VtuReader, CommentsInsideAnAsciiArray) {
  std::string text = vtu(testing::single_hex());
  const auto c = text.find("Name=\"connectivity\"");
  const auto at = text.find("0 1 2 3", c);
  text.replace(at, 7, "0 1 <!-- 9 9 9 --> 2 3");
  EXPECT_EQ(read_text("comment.vtu", text).mesh, testing::single_hex());
}

TEST(VtuReader, AsciiErrorNamesTheLineOfTheToken) {
  std::string text = vtu(testing::single_hex());
  const auto p = text.find("format=\"ascii\">\n");
  const auto line_end = text.find('\n', p);
  // Spread the points over lines, put an InformationKey before them, break the third point.
  std::string points =
      "<InformationKey name=\"k\"><Value index=\"0\">0</Value></InformationKey>\n"
      "0 0 0\n1 0 0\n1 x 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  const auto data_end = text.find('\n', line_end + 1);
  text.replace(line_end + 1, data_end - line_end, points);
  const std::string line = std::to_string(
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("1 x 0")), '\n'));
  expect_contains(read_error("token_line.vtu", text), {"token_line.vtu:" + line + ":", "expected a number, found 'x'"});
}

TEST(VtuReader, NonHexCellNamesTheCellAndItsType) {
  std::string text = vtu(testing::hex_ring(3));
  const auto at = text.find("Name=\"types\"");
  const auto data = text.find("12 12 12", at);
  text.replace(data, 8, "12 10 12");
  expect_contains(read_error("tet.vtu", text), {"tet.vtu:" + line_of(text, "Name=\"types\"") + ":",
                                                "cell 1 has VTK type 10 (tetra)", "only hexahedra"});
  // Cell 1 carries 8 ids: most likely a hexahedron typed wrongly, and the message says so.
  expect_contains(read_error("tet.vtu", text),
                  {"cell 1 has VTK type 10 (tetra) but carries 8 point ids, likely a mislabelled hexahedron"});
  // With 4 ids it is a tetrahedron indeed: no such guess.
  text.replace(text.find("16 24", text.find("Name=\"offsets\"")), 5, "12 24");
  const std::string four = read_error("tet4.vtu", text);
  expect_contains(four, {"cell 1 has VTK type 10 (tetra); hexproof reads only hexahedra (12) and voxels (11)"});
  EXPECT_EQ(four.find("carries"), std::string::npos) << four;
}

TEST(VtuReader, WrongOffsetsAndIndices) {
  std::string text = vtu(testing::hex_ring(3));
  const auto at = text.find("Name=\"offsets\"");
  text.replace(text.find("16 24", at), 5, "15 24");
  expect_contains(read_error("offsets.vtu", text),
                  {"offsets.vtu:" + line_of(text, "Name=\"offsets\"") + ":",
                   "cell 1 (VTK type 12, hexahedron) has 7 points (offset 15), expected 8"});
  // Offsets whose difference overflows a signed 64-bit count (a fuzz finding): a wild offset
  // after a valid one, and far-apart offsets of a cell whose type is not a hexahedron (its size
  // is looked at for the message).
  std::string wild = vtu(testing::hex_ring(3));
  wild.replace(wild.find("8 16 24", wild.find("Name=\"offsets\"")), 7, "8 -9223372036854775808 24");
  expect_contains(read_error("wild.vtu", wild),
                  {"wild.vtu:" + line_of(wild, "Name=\"offsets\"") + ":",
                   "cell 1 (VTK type 12, hexahedron) has offset -9223372036854775808, below the offset 8 before it"});
  std::string wide = vtu(testing::hex_ring(3));
  wide.replace(wide.find("8 16 24", wide.find("Name=\"offsets\"")), 7, "-9000000000000000000 9000000000000000000 24");
  wide.replace(wide.find("12 12 12", wide.find("Name=\"types\"")), 8, "12 10 12");
  const std::string tetra = read_error("wide.vtu", wide);
  expect_contains(tetra, {"cell 1 has VTK type 10 (tetra); hexproof reads only hexahedra (12) and voxels (11)"});
  EXPECT_EQ(tetra.find("carries"), std::string::npos) << tetra;
  wide.replace(wide.find("12 10 12", wide.find("Name=\"types\"")), 8, "12 12 12");
  expect_contains(read_error("wide.vtu", wide),
                  {"cell 0 (VTK type 12, hexahedron) has offset -9000000000000000000, below the offset 0 before it"});
  wide.replace(wide.find("-9000000000000000000"), 20, "8");
  expect_contains(read_error("wide.vtu", wide),
                  {"cell 1 (VTK type 12, hexahedron) has 8999999999999999992 points (offset 9000000000000000000)"});
  // Decreasing offsets are named as such, not as a negative point count.
  std::string down = vtu(testing::hex_ring(3));
  down.replace(down.find("8 16 24", down.find("Name=\"offsets\"")), 7, "8 4 24");
  expect_contains(read_error("down.vtu", down),
                  {"cell 1 (VTK type 12, hexahedron) has offset 4, below the offset 8 before it"});
  std::string range = vtu(testing::single_hex());
  const auto c = range.find("Name=\"connectivity\"");
  range.replace(range.find("0 1 2 3 4 5 6 7", c), 15, "0 1 2 3 4 5 6 8");
  expect_contains(read_error("range.vtu", range), {"range.vtu:" + line_of(range, "Name=\"connectivity\"") + ":",
                                                   "cell 0 references point 8 but the Piece has 8 points"});
  std::string few = vtu(testing::single_hex());
  few.replace(few.find("0 1 2 3 4 5 6 7", few.find("Name=\"connectivity\"")), 15, "0 1 2 3 4 5 6");
  expect_contains(read_error("few.vtu", few), {"few.vtu:" + line_of(few, "Name=\"connectivity\"") + ":",
                                               "DataArray 'connectivity'", "has 7 values, expected 8"});
}

TEST(VtuReader, StructuralErrors) {
  const std::string good = vtu(testing::single_hex());
  const std::string half = good.substr(0, good.find("Name=\"offsets\"") + 30);
  expect_contains(read_error("truncated.vtu", half),
                  {"truncated.vtu:" + line_of(half, "Name=\"offsets\"") + ":", "has no value"});
  expect_contains(read_error("truncated2.vtu", good.substr(0, good.find("</VTKFile>"))),
                  {"truncated2.vtu: byte", "<VTKFile> is not closed"});
  std::string poly = good;
  poly.replace(poly.find("UnstructuredGrid"), 16, "PolyData");
  expect_contains(read_error("poly.vtu", poly), {"poly.vtu:3:", "VTKFile type 'PolyData' is not supported"});
  std::string lz4 = good;
  lz4.replace(lz4.find("byte_order"), 10, "compressor=\"vtkLZ4DataCompressor\" byte_order");
  expect_contains(read_error("lz4.vtu", lz4), {"lz4.vtu:3:", "compressor 'vtkLZ4DataCompressor' is not supported"});
  std::string no_points = good;
  no_points.erase(no_points.find("<Points>"), no_points.find("</Points>") + 10 - no_points.find("<Points>"));
  expect_contains(read_error("nopoints.vtu", no_points), {"nopoints.vtu:5:", "no Points DataArray"});
  std::string mismatched = good;
  mismatched.replace(mismatched.find("</Cells>"), 8, "</Cellz>");
  expect_contains(read_error("mismatch.vtu", mismatched),
                  {"mismatch.vtu:" + line_of(mismatched, "</Cellz>") + ":", "</Cellz> does not close <Cells>"});
  expect_contains(read_error("notxml.vtu", "hello"), {"notxml.vtu:", "no <VTKFile> element"});
  expect_contains(read_error("root.vtu", "<?xml version=\"1.0\"?><Other/>"),
                  {"root.vtu:1:", "root element is <Other>"});
  std::string two = good;
  two.replace(two.find("</Piece>"), 8, "</Piece><Piece NumberOfPoints=\"0\" NumberOfCells=\"0\"></Piece>");
  expect_contains(read_error("two.vtu", two),
                  {"two.vtu:" + line_of(two, "</Piece><Piece") + ":", "more than one <Piece>"});
  std::string attr = good;
  attr.replace(attr.find("NumberOfCells=\"1\""), 17, "NumberOfCells=one");
  expect_contains(read_error("attr.vtu", attr), {"attr.vtu:5:", "not quoted"});
  std::string negative = good;
  negative.replace(negative.find("NumberOfCells=\"1\""), 17, "NumberOfCells=\"-1\"");
  expect_contains(read_error("negative.vtu", negative),
                  {"negative.vtu:5:", "NumberOfCells='-1' is not a non-negative integer"});
  std::string type = good;
  type.replace(type.find("type=\"Float64\""), 14, "type=\"Float16\"");
  expect_contains(read_error("type.vtu", type),
                  {"type.vtu:" + line_of(type, "Float16") + ":", "unsupported type 'Float16'"});
}

TEST(VtuReader, HugeDeclaredCountsAreRefusedBeforeAllocating) {
  std::string text = vtu(testing::single_hex());
  text.replace(text.find("NumberOfPoints=\"8\""), 18, "NumberOfPoints=\"4000000000\"");
  expect_contains(read_error("huge.vtu", text), {"huge.vtu:" + line_of(text, "Name=\"Points\"") + ":",
                                                 "needs 12000000000 values but its text has only"});
  VtuOptions o;
  o.layout = Layout::kInlineOneStream;
  std::string binary = vtu(testing::single_hex(), o);
  binary.replace(binary.find("NumberOfPoints=\"8\""), 18, "NumberOfPoints=\"4000000000\"");
  expect_contains(read_error("huge_binary.vtu", binary), {"huge_binary.vtu:" + line_of(binary, "Name=\"Points\"") + ":",
                                                          "holds 192 bytes, expected 96000000000"});
}

TEST(VtuReader, BinaryHeaderLargerThanTheData) {
  VtuOptions o;
  o.layout = Layout::kAppendedRaw;
  std::string text = vtu(testing::single_hex(), o);
  // Make the Points header (UInt32 192 at the start of the appended data) claim 0x7fffffff bytes.
  const auto start = text.find('_', text.find("<AppendedData")) + 1;
  text.replace(start, 4, std::string("\xff\xff\xff\x7f", 4));
  expect_contains(read_error("header.vtu", text),
                  {"header.vtu:" + line_of(text, "Name=\"Points\"") + ":", "holds 2147483647 bytes, expected 192"});
  std::string offset = vtu(testing::single_hex(), o);
  offset.replace(offset.find("offset=\"0\""), 10, "offset=\"99999\"");
  expect_contains(read_error("offset.vtu", offset),
                  {"offset.vtu:" + line_of(offset, "offset=\"99999\"") + ":", "offset 99999 is beyond"});
}

TEST(VtuReader, CorruptBase64AndZlib) {
  VtuOptions o;
  o.layout = Layout::kInlineOneStream;
  std::string text = vtu(testing::single_hex(), o);
  const auto at = text.find("format=\"binary\">\n  ") + 20;
  text[at + 10] = '*';
  expect_contains(read_error("b64.vtu", text), {"b64.vtu: byte", "invalid"});
  o.zlib = true;
  std::string z = vtu(testing::single_hex(), o);
  const auto body = z.find("format=\"binary\">\n  ") + 20;
  // Corrupt a character deep in the compressed payload of the Points array.
  const auto line_end = z.find('\n', body);
  z[line_end - 8] = z[line_end - 8] == 'A' ? 'B' : 'A';
  expect_contains(read_error("zlib.vtu", z), {"zlib.vtu: byte", "corrupt"});
}

TEST(VtuReader, ZlibBlockClaimingMoreThanZlibCanProduceIsRefused) {
  // One block of 10 compressed bytes claiming 1 GiB: refused before anything is allocated.
  std::string header;
  for (std::uint64_t v : {1ull, 1073741808ull, 1073741808ull, 10ull}) io::append_uint(header, v, 8, false);
  const std::string bomb = io::base64_encode(header) + io::base64_encode(std::string(10, 'x'));
  std::string text =
      "<VTKFile type=\"UnstructuredGrid\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">"
      "<UnstructuredGrid><Piece NumberOfPoints=\"44739242\" NumberOfCells=\"0\"><Points>"
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" +
      bomb +
      "</DataArray></Points><Cells><DataArray type=\"Int64\" Name=\"connectivity\"/>"
      "<DataArray type=\"Int64\" Name=\"offsets\"/><DataArray type=\"UInt8\" Name=\"types\"/>"
      "</Cells></Piece></UnstructuredGrid></VTKFile>";
  // The cap relative to the file's size refuses it first; without that cap, zlib's ratio does.
  expect_contains(read_error("bomb.vtu", text), {"bomb.vtu:1:", "exceed the decompression limit of 134217728"});
  ReadOptions no_ratio;
  no_ratio.max_inflation_ratio = 0;
  expect_contains(parse_error_of([&] { read_mesh_bytes(text, "bomb.vtu", MeshFormat::kVtu, no_ratio); }),
                  {"bomb.vtu:1:", "more than zlib can produce"});
}

TEST(VtuReader, NanCoordinatesAreRefused) {
  std::string text = vtu(testing::single_hex());
  text.replace(text.find("1 1 0"), 5, "1 nan 0");
  expect_contains(read_error("nan.vtu", text), {"nan.vtu:" + line_of(text, "1 nan 0") + ":", "not finite"});
  VtuOptions o;
  o.layout = Layout::kAppendedRaw;
  HexMesh m = testing::single_hex();
  std::string raw = vtu(m, o);
  const auto start = raw.find('_', raw.find("<AppendedData")) + 1 + 4;  // after the UInt32 header
  raw.replace(start + 8, 8, std::string("\0\0\0\0\0\0\xf8\x7f", 8));
  expect_contains(read_error("nan_raw.vtu", raw),
                  {"nan_raw.vtu:" + line_of(raw, "Name=\"Points\"") + ":", "value 1 is not finite"});
}

}  // namespace
}  // namespace hexproof
