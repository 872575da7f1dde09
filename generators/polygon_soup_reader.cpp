#include "generators/polygon_soup_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "reference/io/file_bytes.h"
#include "reference/io/line_reader.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

using u32 = std::uint32_t;

// Points, polygons and corners are numbered with 32 bits.
constexpr std::uint64_t kMaxSoupItems = std::uint64_t{1} << 31;
constexpr std::uint64_t kMaxCorners = std::uint64_t{0xFFFFFFFF};

// Collects polygons; every corner is range-checked and compared with the polygon's others
// (in constant time: a point remembers the last polygon it was a corner of). Messages are
// made only when a check fails.
class SoupBuilder {
 public:
  explicit SoupBuilder(std::string path) { soup_.path = std::move(path); }

  void add_point(double x, double y, double z, std::uint64_t where) {
    if (soup_.point_count() >= kMaxSoupItems) {
      fail_at(where, "more than " + std::to_string(kMaxSoupItems) + " points, the limit");
    }
    soup_.points.insert(soup_.points.end(), {x, y, z});
  }
  std::size_t point_count() const { return soup_.point_count(); }

  // Opens the next polygon, whose position (line or byte) is `where`.
  void begin(std::uint64_t where) {
    if (soup_.polygon_start.empty()) soup_.polygon_start.push_back(0);
    if (soup_.where.size() >= kMaxSoupItems) {
      fail_at(where, "more than " + std::to_string(kMaxSoupItems) + " polygons, the limit");
    }
    soup_.where.push_back(where);
    begin_ = soup_.corners.size();
  }
  // Point `id` (0-based) as the open polygon's next corner, at position `where` (0: the
  // polygon's). `shown` is how the file wrote the corner, for messages; empty: by its point.
  void corner(std::int64_t id, std::string_view shown, std::uint64_t where = 0) {
    const std::size_t p = soup_.where.size() - 1;
    if (where == 0) where = soup_.where[p];
    if (id < 0 || static_cast<std::uint64_t>(id) >= soup_.point_count()) {
      fail_at(where, "polygon " + std::to_string(p + 1) + " references point " + std::string(shown) +
                         " but the file has " + std::to_string(soup_.point_count()) + " points");
    }
    const auto v = static_cast<u32>(id);
    if (stamp_.size() < soup_.point_count()) stamp_.resize(soup_.point_count(), 0);
    if (stamp_[v] == p + 1) {
      fail_at(where, "polygon " + std::to_string(p + 1) + " repeats point " +
                         (shown.empty() ? point_text(soup_, v) : std::string(shown)));
    }
    stamp_[v] = static_cast<u32>(p + 1);
    if (soup_.corners.size() >= kMaxCorners) fail_at(where, "more than " + std::to_string(kMaxCorners) + " corners");
    soup_.corners.push_back(v);
  }
  void end() {
    const std::size_t p = soup_.where.size() - 1;
    if (soup_.corners.size() - begin_ < 3) {
      fail_at(soup_.where[p], "polygon " + std::to_string(p + 1) + " has " +
                                  std::to_string(soup_.corners.size() - begin_) + " corners (at least 3 needed)");
    }
    soup_.polygon_start.push_back(static_cast<u32>(soup_.corners.size()));
  }

  void use_byte_positions() { soup_.byte_positions = true; }
  PolygonSoup finish() {
    if (soup_.polygon_count() == 0) throw ParseError::in_file(soup_.path, "no polygon in the file");
    return std::move(soup_);
  }

  [[noreturn]] void fail_at(std::uint64_t where, const std::string& message) const {
    if (soup_.byte_positions) throw ParseError::at_byte(soup_.path, where, message);
    throw ParseError::at_line(soup_.path, where, message);
  }

 private:
  PolygonSoup soup_;
  std::size_t begin_ = 0;
  std::vector<u32> stamp_;  // per point: 1 + the last polygon it is a corner of, or 0
};

// The lines of a line-structured text format (OBJ, OFF), split into tokens, '#' comments and
// a UTF-8 byte order mark left out.
class TokenLines {
 public:
  explicit TokenLines(std::string_view text) : text_(text) {
    if (text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
  }
  // The next line that holds a token; false at the end of the text.
  bool next(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (tokens.empty() && pos_ < text_.size()) {
      ++line_;
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view content = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      if (const std::size_t hash = content.find('#'); hash != std::string_view::npos) content = content.substr(0, hash);
      for (std::size_t i = 0; i < content.size();) {
        while (i < content.size() && io::is_separator(content[i])) ++i;
        const std::size_t start = i;
        while (i < content.size() && !io::is_separator(content[i])) ++i;
        if (i > start) tokens.push_back(content.substr(start, i - start));
      }
    }
    return !tokens.empty();
  }
  std::uint64_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::uint64_t line_ = 0;
};

double finite_coordinate(std::string_view token, const std::string& path, std::uint64_t line) {
  double x = 0;
  if (io::parse_double(token, x) != io::DoubleParse::kOk || !std::isfinite(x)) {
    throw ParseError::at_line(path, line, "expected a finite coordinate, found " + io::quoted(token));
  }
  return x;
}

PolygonSoup read_obj(std::string_view text, const std::string& path) {
  // Faces are kept until the end: a positive index may name a vertex that comes later.
  struct Face {
    std::uint64_t line;
    std::size_t begin;  // into ids
  };
  std::vector<Face> faces;
  std::vector<std::int64_t> ids;  // 0-based; a negative index is resolved where it stands
  std::vector<std::string_view> shown;
  SoupBuilder soup(path);
  TokenLines lines(text);
  std::vector<std::string_view> tokens;
  while (lines.next(tokens)) {
    if (tokens[0] == "v") {
      if (tokens.size() < 4 || tokens.size() > 8) {
        throw ParseError::at_line(path, lines.line(),
                                  "a vertex needs x y z (then optionally w, or a colour r g b [a])");
      }
      soup.add_point(finite_coordinate(tokens[1], path, lines.line()), finite_coordinate(tokens[2], path, lines.line()),
                     finite_coordinate(tokens[3], path, lines.line()), lines.line());
    } else if (tokens[0] == "f") {
      faces.push_back({lines.line(), ids.size()});
      const auto seen = static_cast<std::int64_t>(soup.point_count());
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view index = tokens[k].substr(0, tokens[k].find('/'));
        std::int64_t v = 0;
        if (!io::parse_int64(index, v) || v == 0) {
          throw ParseError::at_line(path, lines.line(), "expected a vertex index, found " + io::quoted(tokens[k]));
        }
        // Negative indices count back from the last vertex read.
        if (v < -seen) {
          throw ParseError::at_line(path, lines.line(),
                                    "face references vertex " + std::string(index) + " but only " +
                                        std::to_string(seen) + " vertices come before it");
        }
        ids.push_back(v > 0 ? v - 1 : seen + v);
        shown.push_back(index);
      }
    }
    // Texture coordinates, normals, groups, materials, lines and the like leave the surface as it is.
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::size_t end = f + 1 < faces.size() ? faces[f + 1].begin : ids.size();
    soup.begin(faces[f].line);
    for (std::size_t k = faces[f].begin; k < end; ++k) soup.corner(ids[k], shown[k]);
    soup.end();
  }
  return soup.finish();
}

// [ST][C][N]OFF (any case), the letters saying what a point's line carries past x y z
// (texture coordinates, a colour, a normal; all skipped). Some writers glue the first count to
// the keyword ("OFF4 4 0"): that count is returned in `glued`.
bool split_off_keyword(std::string_view token, std::string_view& glued) {
  std::size_t at = 0;
  while (at + 3 <= token.size() && !io::iequals(token.substr(at, 3), "OFF")) ++at;
  if (at + 3 > token.size()) return false;
  for (char c : token.substr(0, at)) {
    if (std::string_view("STCNstcn").find(c) == std::string_view::npos) return false;
  }
  glued = token.substr(at + 3);
  return glued.empty() || std::all_of(glued.begin(), glued.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// OFF is read line by line: a point or a polygon is one line, so an error names its line (a
// short record does not borrow the next line's numbers).
PolygonSoup read_off(std::string_view text, const std::string& path) {
  TokenLines lines(text);
  std::vector<std::string_view> tokens;
  if (!lines.next(tokens)) throw ParseError::in_file(path, "empty file: expected OFF");
  // The keyword is optional (files without it start with the counts).
  std::int64_t first_count = 0;
  const bool keyword = !io::parse_int64(tokens[0], first_count);
  std::string_view glued;
  if (keyword && !split_off_keyword(tokens[0], glued)) {
    const bool other_dimension = tokens[0].ends_with("4OFF") || tokens[0].ends_with("nOFF");
    throw ParseError::at_line(path, lines.line(),
                              "expected OFF (or COFF, NOFF, STOFF...), found " + io::quoted(tokens[0]) +
                                  (other_dimension ? " (4OFF and nOFF, other dimensions, are not read)" : ""));
  }
  // The counts follow on the keyword's line, or on the next line.
  std::vector<std::string_view> counts(tokens.begin() + (keyword ? 1 : 0), tokens.end());
  if (!glued.empty()) counts.insert(counts.begin(), glued);
  if (!counts.empty() && io::iequals(counts[0], "BINARY")) {
    throw ParseError::at_line(path, lines.line(), "binary OFF is not read; write the surface as ASCII OFF");
  }
  if (counts.empty()) {
    if (!lines.next(tokens)) throw ParseError::at_line(path, lines.line(), "the point and polygon counts are missing");
    counts = tokens;
  }
  const auto count = [&](std::size_t k, const char* what) {
    std::int64_t n = 0;
    if (k >= counts.size() || !io::parse_int64(counts[k], n) || n < 0) {
      throw ParseError::at_line(path, lines.line(),
                                std::string("expected the ") + what + " count" +
                                    (k < counts.size() ? ", found " + io::quoted(counts[k]) : std::string()));
    }
    return static_cast<std::uint64_t>(n);
  };
  const std::uint64_t np = count(0, "point"), nf = count(1, "polygon");  // an edge count may follow, unused
  SoupBuilder soup(path);
  const auto more = [&](std::uint64_t read, std::uint64_t declared, const char* what) {
    if (!lines.next(tokens)) {
      throw ParseError::at_line(path, lines.line(),
                                "unexpected end of file: the header declares " + std::to_string(declared) + " " + what +
                                    ", the file holds " + std::to_string(read));
    }
  };
  for (std::uint64_t i = 0; i < np; ++i) {
    more(i, np, "points");
    if (tokens.size() < 3) throw ParseError::at_line(path, lines.line(), "a point needs x y z");
    soup.add_point(finite_coordinate(tokens[0], path, lines.line()), finite_coordinate(tokens[1], path, lines.line()),
                   finite_coordinate(tokens[2], path, lines.line()), lines.line());
  }
  for (std::uint64_t f = 0; f < nf; ++f) {
    more(f, nf, "polygons");
    std::int64_t k = 0;
    if (!io::parse_int64(tokens[0], k)) {
      throw ParseError::at_line(path, lines.line(),
                                "expected a polygon's corner count, found " + io::quoted(tokens[0]));
    }
    soup.begin(lines.line());
    if (k < 0 || static_cast<std::uint64_t>(k) > tokens.size() - 1) {
      throw ParseError::at_line(path, lines.line(),
                                "polygon " + std::to_string(f + 1) + " declares " + std::to_string(k) +
                                    " corners but its line holds " + std::to_string(tokens.size() - 1) + " numbers");
    }
    for (std::int64_t j = 1; j <= k; ++j) {
      std::int64_t v = 0;
      if (!io::parse_int64(tokens[j], v)) {
        throw ParseError::at_line(path, lines.line(), "expected a point index, found " + io::quoted(tokens[j]));
      }
      soup.corner(v, tokens[j]);
    }
    soup.end();  // what follows the corners on the line, a colour, is skipped
  }
  if (lines.next(tokens)) {
    throw ParseError::at_line(path, lines.line(),
                              "more than the " + std::to_string(nf) + " polygons the header declares");
  }
  return soup.finish();
}

// STL corners are repeated per facet: corners at the same coordinates (bit for bit, -0 as 0)
// are one point, numbered in order of first appearance.
class PointMerger {
 public:
  explicit PointMerger(SoupBuilder& soup) : soup_(soup) {}
  std::int64_t id_of(double x, double y, double z, std::uint64_t where) {
    const Key key{bits(x), bits(y), bits(z)};
    const auto [it, added] = ids_.try_emplace(key, ids_.size());
    if (added) soup_.add_point(x, y, z, where);
    return static_cast<std::int64_t>(it->second);
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (std::uint64_t v : k) h = (h ^ v) * 0xBF58476D1CE4E5B9ull;
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  static std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v == 0 ? 0.0 : v); }

  SoupBuilder& soup_;
  std::unordered_map<Key, std::size_t, Hash> ids_;
};

PolygonSoup read_stl_ascii(std::string_view text, const std::string& path) {
  io::LineReader in(text, path);
  SoupBuilder soup(path);
  PointMerger merger(soup);
  const auto expect = [&](std::string_view word) {
    const std::string_view t = in.next(word);
    if (!io::iequals(t, word)) in.fail("expected " + std::string(word) + ", found " + io::quoted(t));
  };
  while (!in.at_end()) {
    expect("solid");
    in.rest_of_line();  // the solid's name
    for (;;) {
      const std::string_view t = in.next("facet or endsolid");
      if (io::iequals(t, "endsolid")) {
        in.rest_of_line();
        break;
      }
      if (!io::iequals(t, "facet")) in.fail("expected facet or endsolid, found " + io::quoted(t));
      soup.begin(in.line());
      expect("normal");
      // The normal is not used, and degenerate facets often carry "nan nan nan": not checked.
      for (int k = 0; k < 3; ++k) in.next("normal");
      expect("outer");
      expect("loop");
      for (;;) {
        const std::string_view v = in.next("vertex or endloop");
        if (io::iequals(v, "endloop")) break;
        if (!io::iequals(v, "vertex")) in.fail("expected vertex or endloop, found " + io::quoted(v));
        const std::uint64_t line = in.line();
        const double x = in.read_double("vertex x"), y = in.read_double("vertex y"), z = in.read_double("vertex z");
        soup.corner(merger.id_of(x, y, z, line), {}, line);
      }
      soup.end();
      expect("endfacet");
    }
  }
  return soup.finish();
}

constexpr std::size_t kStlHeaderBytes = 84, kStlFacetBytes = 50;

std::uint32_t little_endian_u32(const char* p) {
  std::uint32_t u = 0;
  for (int i = 3; i >= 0; --i) u = u << 8 | static_cast<unsigned char>(p[i]);
  return u;
}
float little_endian_float(const char* p) { return std::bit_cast<float>(little_endian_u32(p)); }
// The count after the 80-byte header of a binary STL (the caller checks that there are 84 bytes).
std::uint64_t stl_triangle_count(std::string_view bytes) { return little_endian_u32(bytes.data() + 80); }

// Reads the header's count of triangles; bytes after them (some writers pad) are not read.
PolygonSoup read_stl_binary(std::string_view bytes, const std::string& path) {
  const std::uint64_t n = stl_triangle_count(bytes);
  SoupBuilder soup(path);
  soup.use_byte_positions();
  PointMerger merger(soup);
  for (std::uint64_t t = 0; t < n; ++t) {
    const std::size_t at = kStlHeaderBytes + kStlFacetBytes * t;
    soup.begin(at);
    for (int c = 0; c < 3; ++c) {
      const std::size_t corner_at = at + 12 + 12 * c;  // after the normal
      const char* p = bytes.data() + corner_at;
      const double x = little_endian_float(p), y = little_endian_float(p + 4), z = little_endian_float(p + 8);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        throw ParseError::at_byte(path, corner_at,
                                  "triangle " + std::to_string(t + 1) + " has a corner that is not finite");
      }
      soup.corner(merger.id_of(x, y, z, corner_at), {}, corner_at);
    }
    soup.end();
  }
  return soup.finish();
}

// ASCII when the file is text starting with "solid"; binary otherwise (binary files may start
// with "solid" too, and are then told apart by a byte no text holds, such as the NULs of a
// small triangle count), when it holds the triangles its header counts.
PolygonSoup read_stl(std::string_view bytes, const std::string& path) {
  std::string_view text = bytes;
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  while (!text.empty() && io::is_separator(text.front())) text.remove_prefix(1);
  const bool solid = io::istarts_with(text, "solid");
  const auto binary_byte = std::find_if(
      bytes.begin(), bytes.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 && !io::is_separator(c); });
  if (solid && binary_byte == bytes.end()) return read_stl_ascii(bytes, path);
  if (bytes.size() < kStlHeaderBytes) {
    throw ParseError::in_file(path,
                              "not an STL file: not ASCII STL (text starting with 'solid') and shorter than "
                              "the 84-byte header of a binary STL");
  }
  const std::uint64_t n = stl_triangle_count(bytes);
  if (bytes.size() < kStlHeaderBytes + kStlFacetBytes * n) {
    // A file that starts as ASCII STL and holds but a stray control byte or two is most likely
    // ASCII (a binary file holds many: the zeros of its count, normals and attributes).
    const auto binary_bytes = std::count_if(
        binary_byte, bytes.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 && !io::is_separator(c); });
    const std::string hint = solid && binary_bytes <= 3
                                 ? "; or, read as ASCII STL (it starts with 'solid'), it holds a control byte (" +
                                       std::to_string(static_cast<unsigned char>(*binary_byte)) + ") at byte " +
                                       std::to_string(binary_byte - bytes.begin()) + ", which no text holds"
                                 : "";
    throw ParseError::at_byte(path, 80,
                              "binary STL header declares " + std::to_string(n) + " triangles, which take " +
                                  std::to_string(kStlHeaderBytes + kStlFacetBytes * n) + " bytes, but the file has " +
                                  std::to_string(bytes.size()) + hint);
  }
  return read_stl_binary(bytes, path);
}

}  // namespace

std::string PolygonSoup::position_of(std::size_t p) const {
  return byte_positions ? path + ": byte " + std::to_string(where[p]) + ": "
                        : path + ":" + std::to_string(where[p]) + ": ";
}

std::string point_text(const PolygonSoup& soup, std::uint32_t v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.9g, %.9g, %.9g)", soup.points[3 * std::size_t{v}],
                soup.points[3 * std::size_t{v} + 1], soup.points[3 * std::size_t{v} + 2]);
  return text;
}

bool soup_format_of(const std::filesystem::path& path, SoupFormat& format) {
  const std::string ext = path.extension().string();
  if (io::iequals(ext, ".obj")) {
    format = SoupFormat::kObj;
  } else if (io::iequals(ext, ".off")) {
    format = SoupFormat::kOff;
  } else if (io::iequals(ext, ".stl")) {
    format = SoupFormat::kStl;
  } else {
    return false;
  }
  return true;
}

PolygonSoup read_polygon_soup(std::string_view bytes, const std::string& path, SoupFormat format) {
  switch (format) {
    case SoupFormat::kObj:
      return read_obj(bytes, path);
    case SoupFormat::kOff:
      return read_off(bytes, path);
    case SoupFormat::kStl:
      return read_stl(bytes, path);
  }
  throw InternalError("read_polygon_soup: unknown format");
}

PolygonSoup read_polygon_soup(const std::filesystem::path& path, SoupFormat format) {
  const detail::Buffer<char> bytes = io::read_file_bytes(path, "surface");
  return read_polygon_soup(std::string_view(bytes.data(), bytes.size()), path.string(), format);
}

}  // namespace hexproof::generators
