// Polygon soups from Wavefront .obj, .off and .stl files (ASCII and binary), read by hexproof's
// own readers so that every error names the file and the line (binary STL: the byte offset)
// of the problem. The closed surfaces of tetsplit, octree and cut, and the quad surfaces of
// sweep, start from here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hexproof::generators {

enum class SoupFormat { kObj, kOff, kStl };

struct PolygonSoup {
  std::string path;
  std::vector<double> points;                // 3 per point, in file order (STL: first appearance)
  std::vector<std::uint32_t> polygon_start;  // polygon p's corners: corners[polygon_start[p] .. [p + 1])
  std::vector<std::uint32_t> corners;        // point ids, each < point count, none repeated in a polygon
  std::vector<std::uint64_t> where;          // each polygon's line, or byte offset when byte_positions
  bool byte_positions = false;               // binary STL

  std::size_t point_count() const { return points.size() / 3; }
  std::size_t polygon_count() const { return polygon_start.empty() ? 0 : polygon_start.size() - 1; }
  std::size_t size_of(std::size_t p) const { return polygon_start[p + 1] - polygon_start[p]; }
  // "PATH:LINE: " (or "PATH: byte N: ") for polygon p, to start a message with.
  std::string position_of(std::size_t p) const;
};

// Point v as "(x, y, z)", for messages.
std::string point_text(const PolygonSoup& soup, std::uint32_t v);

// The format a file name's extension names (.obj, .off, .stl, any case); false for another.
bool soup_format_of(const std::filesystem::path& path, SoupFormat& format);

// Reads a soup of polygons of 3 or more corners. Throws ParseError naming the file and the
// line (or byte) of the problem: a malformed or non-finite number, a record short of numbers,
// an index out of range, a polygon repeating a corner, binary OFF (not read), a binary STL
// shorter than its triangle count, no polygon at all, more than 2^31 points or polygons.
// OBJ: "v x y z [w | r g b [a]]" and "f" with 1-based (naming any vertex of the file) or
// negative (counting back from the face) indices, in a/b/c forms too; other records skipped.
// OFF: [ST][C][N]OFF, the counts (on the keyword's line, glued to it, or on the next), one
// point per line (values past x y z, such as colours, skipped), one polygon "k i1 .. ik" per
// line (a colour after it skipped), '#' comments. STL: ASCII (one or more solids, normals not
// read) or binary (bytes after the counted triangles not read); corners at the same
// coordinates are one point. A UTF-8 byte order mark is skipped.
PolygonSoup read_polygon_soup(std::string_view bytes, const std::string& path, SoupFormat format);
PolygonSoup read_polygon_soup(const std::filesystem::path& path, SoupFormat format);

}  // namespace hexproof::generators
