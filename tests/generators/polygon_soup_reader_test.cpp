// The polygon soup reader (.off, .obj, .stl ASCII and binary): what each format's variants
// read to, and that every error names the file and the line (binary STL: the byte).
#include "generators/polygon_soup_reader.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

// The unit cube's 8 corners and its 6 outward quads (0-based), to write in every format.
const double kCube[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

std::string cube_stl_ascii() {
  std::string s = "solid cube\n";
  for (const auto& q : kQuads) {
    for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s += "  facet normal 0 0 0\n    outer loop\n";
      for (int v : tri) {
        s += "      vertex " + std::to_string(kCube[v][0]) + " " + std::to_string(kCube[v][1]) + " " +
             std::to_string(kCube[v][2]) + "\n";
      }
      s += "    endloop\n  endfacet\n";
    }
  }
  return s + "endsolid cube\n";
}

void put_u32(std::string& s, std::uint32_t u) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>(u >> (8 * i) & 0xFF);
}

// A binary STL whose 80-byte header starts with "solid", as many writers' do.
std::string cube_stl_binary() {
  std::string s = "solid written by a binary writer";
  s.resize(80, ' ');
  put_u32(s, 12);
  for (const auto& q : kQuads) {
    for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      for (int k = 0; k < 3; ++k) put_u32(s, 0);  // the normal
      for (int v : tri) {
        for (int k = 0; k < 3; ++k) put_u32(s, std::bit_cast<std::uint32_t>(static_cast<float>(kCube[v][k])));
      }
      s += std::string(2, '\0');  // attribute bytes
    }
  }
  return s;
}

std::string error_of(const std::string& bytes, const std::string& name, SoupFormat format) {
  try {
    read_polygon_soup(bytes, name, format);
  } catch (const ParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was read";
  return {};
}

TEST(PolygonSoupReader, OffVariantsRead) {
  // COFF with colours after each point and polygon, the counts on the keyword's line, comments.
  const PolygonSoup s = read_polygon_soup(
      "COFF 8 6 0 # a coloured cube\n0 0 0 255 0 0\n1 0 0 255 0 0\n1 1 0 0 0 0\n0 1 0 0 0 0\n"
      "0 0 1 1 1 1\n1 0 1 1 1 1\n1 1 1 1 1 1\n0 1 1 1 1 1\n"
      "# the quads\n4 0 3 2 1 255 0 0\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n",
      "cube.off", SoupFormat::kOff);
  EXPECT_EQ(s.point_count(), 8u);
  ASSERT_EQ(s.polygon_count(), 6u);
  EXPECT_EQ(s.size_of(0), 4u);
  EXPECT_EQ(std::vector<std::uint32_t>(s.corners.begin(), s.corners.begin() + 4),
            (std::vector<std::uint32_t>{0, 3, 2, 1}));
  EXPECT_EQ(s.where[0], 11u);  // polygons keep their lines
  EXPECT_EQ(s.where[5], 16u);
  EXPECT_EQ(s.points[3 * 6 + 2], 1.0);
}

TEST(PolygonSoupReader, OffErrorsNameTheLine) {
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(error_of(head + "3 0 1 3\n", "far.off", SoupFormat::kOff),
            "far.off:6: polygon 1 references point 3 but the file has 3 points");
  EXPECT_EQ(error_of(head + "3 0 1 1\n", "rep.off", SoupFormat::kOff), "rep.off:6: polygon 1 repeats point 1");
  EXPECT_EQ(error_of(head + "2 0 1\n", "two.off", SoupFormat::kOff),
            "two.off:6: polygon 1 has 2 corners (at least 3 needed)");
  EXPECT_EQ(error_of(head + "3 0 1 2\n3 0 1 2\n", "more.off", SoupFormat::kOff),
            "more.off:7: more than the 1 polygons the header declares");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 inf 0\n", "inf.off", SoupFormat::kOff),
            "inf.off:4: expected a finite coordinate, found 'inf'");
  EXPECT_EQ(error_of("OFF\n3000 1 0\n0 0 0\n", "count.off", SoupFormat::kOff),
            "count.off:3: unexpected end of file: the header declares 3000 points, the file holds 1");
  // A record short of numbers is named at its own line, not where the numbers ran out.
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "shortpt.off", SoupFormat::kOff),
            "shortpt.off:4: a point needs x y z");
  EXPECT_EQ(error_of(head + "3 0 1\n", "shortpoly.off", SoupFormat::kOff),
            "shortpoly.off:6: polygon 1 declares 3 corners but its line holds 2 numbers");
  EXPECT_EQ(error_of("OFF\n3\n", "onecount.off", SoupFormat::kOff), "onecount.off:2: expected the polygon count");
  EXPECT_EQ(error_of("OFF BINARY\n", "bin.off", SoupFormat::kOff),
            "bin.off:1: binary OFF is not read; write the surface as ASCII OFF");
  EXPECT_EQ(error_of("4OFF\n", "4d.off", SoupFormat::kOff),
            "4d.off:1: expected OFF (or COFF, NOFF, STOFF...), found '4OFF' (4OFF and nOFF, other dimensions, are not "
            "read)");
  EXPECT_EQ(error_of("MESH\n", "word.off", SoupFormat::kOff),
            "word.off:1: expected OFF (or COFF, NOFF, STOFF...), found 'MESH'");
  EXPECT_EQ(error_of("OFF\n0 0 0\n", "empty.off", SoupFormat::kOff), "empty.off: no polygon in the file");
}

TEST(PolygonSoupReader, ObjFacesOfAnySizeWithEveryIndexForm) {
  const PolygonSoup s = read_polygon_soup(
      "# a square pyramid\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\nv 0 1 0\nv 0.5 0.5 1\nvt 0 0\nvn 0 0 1\n"
      "g sides\nf 1/1 4/1 3/1 2/1\nf 1//1 2//1 5//1\nf 2/1/1 3/1/1 5/1/1\nf -2 -4 -1\nf 4 1 5\nl 1 2\n",
      "pyramid.obj", SoupFormat::kObj);
  EXPECT_EQ(s.point_count(), 5u);
  ASSERT_EQ(s.polygon_count(), 5u);
  EXPECT_EQ(s.size_of(0), 4u);
  EXPECT_EQ(s.size_of(1), 3u);
  // "f -2 -4 -1" after 5 vertices: 4 2 5, 0-based 3 1 4.
  EXPECT_EQ(std::vector<std::uint32_t>(s.corners.begin() + 10, s.corners.begin() + 13),
            (std::vector<std::uint32_t>{3, 1, 4}));
  EXPECT_EQ(s.where[3], 13u);
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "ahead.obj", SoupFormat::kObj),
            "ahead.obj:3: polygon 1 references point 3 but the file has 2 points");
  // A positive index may name a vertex that comes after the face.
  const PolygonSoup later = read_polygon_soup("v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n", "later.obj", SoupFormat::kObj);
  EXPECT_EQ(later.corners, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "back.obj", SoupFormat::kObj),
            "back.obj:4: face references vertex -4 but only 3 vertices come before it");
  EXPECT_EQ(error_of("v 0 0\n", "short.obj", SoupFormat::kObj),
            "short.obj:1: a vertex needs x y z (then optionally w, or a colour r g b [a])");
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "word.obj", SoupFormat::kObj),
            "word.obj:4: expected a vertex index, found 'x'");
}

TEST(PolygonSoupReader, StlAsciiAndBinaryGiveTheSameSoup) {
  const PolygonSoup ascii = read_polygon_soup(cube_stl_ascii(), "cube.stl", SoupFormat::kStl);
  const PolygonSoup binary = read_polygon_soup(cube_stl_binary(), "cube_b.stl", SoupFormat::kStl);
  EXPECT_EQ(ascii.point_count(), 8u);  // corners at the same coordinates are one point
  EXPECT_EQ(ascii.polygon_count(), 12u);
  EXPECT_EQ(ascii.points, binary.points);
  EXPECT_EQ(ascii.corners, binary.corners);
  EXPECT_EQ(ascii.where[1], 9u);  // each facet's line
  EXPECT_FALSE(ascii.byte_positions);
  EXPECT_TRUE(binary.byte_positions);
  EXPECT_EQ(binary.where[1], 84u + 50u);  // each triangle's byte offset
  // Two solids in one file, upper case and CRLF line ends.
  std::string twice = cube_stl_ascii() + cube_stl_ascii();
  for (std::size_t at = twice.find("solid"); at != std::string::npos; at = twice.find("solid", at + 5)) {
    twice.replace(at, 5, "SOLID");
  }
  std::string crlf;
  for (char c : twice) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const PolygonSoup two = read_polygon_soup(crlf, "two.stl", SoupFormat::kStl);
  EXPECT_EQ(two.point_count(), 8u);
  EXPECT_EQ(two.polygon_count(), 24u);
}

TEST(PolygonSoupReader, StlErrorsNameTheLineOrTheByte) {
  std::string ascii = cube_stl_ascii();
  ascii.replace(ascii.find("endloop"), 7, "endlop");
  EXPECT_EQ(error_of(ascii, "typo.stl", SoupFormat::kStl), "typo.stl:7: expected vertex or endloop, found 'endlop'");
  std::string flat = cube_stl_ascii();
  const std::size_t second = flat.find("vertex", flat.find("vertex") + 1);
  flat.replace(second, flat.find('\n', second) - second, "vertex 0.000000 0.000000 0.000000");
  EXPECT_EQ(error_of(flat, "flat.stl", SoupFormat::kStl), "flat.stl:5: polygon 1 repeats point (0, 0, 0)");
  std::string cut = cube_stl_binary();
  cut.pop_back();
  EXPECT_EQ(error_of(cut, "cut.stl", SoupFormat::kStl),
            "cut.stl: byte 80: binary STL header declares 12 triangles, which take 684 bytes, but the file has 683");
  std::string nan = cube_stl_binary();
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(std::numeric_limits<float>::quiet_NaN());
  std::memcpy(&nan[84 + 50 + 12 + 12 + 4], &bits, 4);  // triangle 2, corner 2, y
  EXPECT_EQ(error_of(nan, "nan.stl", SoupFormat::kStl),
            "nan.stl: byte 158: triangle 2 has a corner that is not finite");
  EXPECT_EQ(error_of("hello", "tiny.stl", SoupFormat::kStl),
            "tiny.stl: not an STL file: not ASCII STL (text starting with 'solid') and shorter than the 84-byte "
            "header of a binary STL");
}

// What real files carry that a strict reader would trip on: a UTF-8 byte order mark, counts
// glued to the OFF keyword, without the edge count or without the keyword at all, NaN normals of degenerate STL facets,
// bytes after a binary STL's triangles, a stray control byte in an ASCII STL.
TEST(PolygonSoupReader, WhatRealFilesCarry) {
  const std::string tet_off = "4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  const PolygonSoup off = read_polygon_soup("OFF\n" + tet_off, "tet.off", SoupFormat::kOff);
  for (const std::string& variant :
       {"OFF" + tet_off, "\xEF\xBB\xBFOFF\n" + tet_off, "OFF\n4 4\n" + tet_off.substr(tet_off.find('\n') + 1), tet_off,
        "off\n" + tet_off}) {
    const PolygonSoup v = read_polygon_soup(variant, "v.off", SoupFormat::kOff);
    EXPECT_EQ(v.points, off.points) << variant;
    EXPECT_EQ(v.corners, off.corners) << variant;
  }
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(read_polygon_soup("\xEF\xBB\xBF" + obj, "bom.obj", SoupFormat::kObj).point_count(), 3u);
  const PolygonSoup stl = read_polygon_soup(cube_stl_ascii(), "cube.stl", SoupFormat::kStl);
  EXPECT_EQ(read_polygon_soup("\xEF\xBB\xBF" + cube_stl_ascii(), "bom.stl", SoupFormat::kStl).corners, stl.corners);
  std::string nan_normals = cube_stl_ascii();
  nan_normals.replace(nan_normals.find("normal 0 0 0"), 12, "normal nan nan nan");
  EXPECT_EQ(read_polygon_soup(nan_normals, "nan.stl", SoupFormat::kStl).corners, stl.corners);
  EXPECT_EQ(read_polygon_soup(cube_stl_binary() + "\n\n", "padded.stl", SoupFormat::kStl).corners, stl.corners);
  const std::string ctrl_z = error_of(cube_stl_ascii() + "\x1a", "ctrlz.stl", SoupFormat::kStl);
  EXPECT_EQ(ctrl_z.rfind("ctrlz.stl: byte 80: binary STL header declares", 0), 0u) << ctrl_z;
  EXPECT_NE(ctrl_z.find("read as ASCII STL (it starts with 'solid'), it holds a control byte (26) at byte " +
                        std::to_string(cube_stl_ascii().size())),
            std::string::npos)
      << ctrl_z;
}

// A polygon of 200k corners (the repeated-corner check once compared each corner with all the
// polygon's others: 6 s here, 40 min for a 78 MB face).
TEST(PolygonSoupReader, AHugePolygonIsRead) {
  std::string obj;
  const int n = 200000;
  for (int i = 0; i < n; ++i) obj += "v " + std::to_string(i) + " 0 0\n";
  obj += "f";
  for (int i = 1; i <= n; ++i) obj += " " + std::to_string(i);
  const PolygonSoup s = read_polygon_soup(obj + "\n", "big.obj", SoupFormat::kObj);
  EXPECT_EQ(s.size_of(0), static_cast<std::size_t>(n));
  EXPECT_EQ(error_of(obj + " 1\n", "rep.obj", SoupFormat::kObj), "rep.obj:200001: polygon 1 repeats point 1");
}

// Every prefix of each format's file reads or gives a ParseError, never anything else.
TEST(PolygonSoupReader, EveryTruncationReadsOrGivesParseError) {
  const std::pair<std::string, SoupFormat> files[] = {
      {"OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", SoupFormat::kOff},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1/1 2/1 4/1\nf 2//1 3//1 4//1\nf -4 -1 -2\n", SoupFormat::kObj},
      {cube_stl_ascii(), SoupFormat::kStl},
      {cube_stl_binary(), SoupFormat::kStl}};
  for (const auto& [bytes, format] : files) {
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      try {
        read_polygon_soup(bytes.substr(0, n), "cut", format);
      } catch (const ParseError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << "prefix " << n << ": " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace hexproof::generators
