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

// Point and polygon counts: ids are 32-bit, and an OFF header is checked before anything is
// allocated for it.
constexpr std::uint64_t kMaxSoupItems = std::uint64_t{1} << 31;

// Collects polygons; every corner is range-checked and compared with the polygon's others.
class SoupBuilder {
 public:
  explicit SoupBuilder(std::string path) { soup_.path = std::move(path); }

  void add_point(double x, double y, double z) { soup_.points.insert(soup_.points.end(), {x, y, z}); }

  // Opens polygon `number` (1-based in messages) at `where`.
  void begin(std::uint64_t where) {
    if (soup_.polygon_start.empty()) soup_.polygon_start.push_back(0);
    soup_.where.push_back(where);
    begin_ = soup_.corners.size();
  }
  // Point `id` (0-based) as the polygon's next corner; `shown` is how the file wrote it.
  void corner(std::int64_t id, std::string_view shown) {
    const std::size_t p = soup_.where.size() - 1;
    if (id < 0 || static_cast<std::uint64_t>(id) >= soup_.point_count()) {
      fail(p, "polygon " + std::to_string(p + 1) + " references point " + std::string(shown) + " but the file has " +
                  std::to_string(soup_.point_count()) + " points");
    }
    const auto v = static_cast<u32>(id);
    for (std::size_t k = begin_; k < soup_.corners.size(); ++k) {
      if (soup_.corners[k] == v) fail(p, "polygon " + std::to_string(p + 1) + " repeats point " + std::string(shown));
    }
    soup_.corners.push_back(v);
  }
  void end() {
    const std::size_t p = soup_.where.size() - 1;
    if (soup_.corners.size() - begin_ < 3) {
      fail(p, "polygon " + std::to_string(p + 1) + " has " + std::to_string(soup_.corners.size() - begin_) +
                  " corners (at least 3 needed)");
    }
    soup_.polygon_start.push_back(static_cast<u32>(soup_.corners.size()));
  }

  void use_byte_positions() { soup_.byte_positions = true; }
  PolygonSoup finish() {
    if (soup_.polygon_count() == 0) throw ParseError::in_file(soup_.path, "no polygon in the file");
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(std::size_t p, const std::string& message) const {
    if (soup_.byte_positions) throw ParseError::at_byte(soup_.path, soup_.where[p], message);
    throw ParseError::at_line(soup_.path, soup_.where[p], message);
  }

  PolygonSoup soup_;
  std::size_t begin_ = 0;
};

// The tokens of one line, without its comment.
void split_line(std::string_view content, std::vector<std::string_view>& tokens) {
  if (const std::size_t hash = content.find('#'); hash != std::string_view::npos) content = content.substr(0, hash);
  tokens.clear();
  for (std::size_t i = 0; i < content.size();) {
    while (i < content.size() && io::is_separator(content[i])) ++i;
    const std::size_t start = i;
    while (i < content.size() && !io::is_separator(content[i])) ++i;
    if (i > start) tokens.push_back(content.substr(start, i - start));
  }
}

PolygonSoup read_obj(std::string_view text, const std::string& path) {
  SoupBuilder soup(path);
  std::uint64_t line = 0;
  std::size_t points = 0;
  std::vector<std::string_view> tokens;
  for (std::size_t pos = 0; pos < text.size();) {
    ++line;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    split_line(text.substr(pos, end - pos), tokens);
    pos = end + 1;
    if (tokens.empty()) continue;
    if (tokens[0] == "v") {
      if (tokens.size() < 4 || tokens.size() > 7) {
        throw ParseError::at_line(path, line, "a vertex needs x y z (then optionally w, or a colour r g b)");
      }
      std::array<double, 3> x{};
      for (int k = 0; k < 3; ++k) {
        if (io::parse_double(tokens[k + 1], x[k]) != io::DoubleParse::kOk || !std::isfinite(x[k])) {
          throw ParseError::at_line(path, line, "expected a finite coordinate, found " + io::quoted(tokens[k + 1]));
        }
      }
      soup.add_point(x[0], x[1], x[2]);
      ++points;
    } else if (tokens[0] == "f") {
      soup.begin(line);
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view index = tokens[k].substr(0, tokens[k].find('/'));
        std::int64_t v = 0;
        if (!io::parse_int64(index, v) || v == 0) {
          throw ParseError::at_line(path, line, "expected a vertex index, found " + io::quoted(tokens[k]));
        }
        // Positive indices are 1-based; negative ones count back from the last vertex read.
        // Only the vertices before the face may be named.
        const auto seen = static_cast<std::int64_t>(points);
        if (v > seen || v < -seen) {
          throw ParseError::at_line(path, line,
                                    "face references vertex " + std::string(index) + " but only " +
                                        std::to_string(seen) + " vertices come before it");
        }
        soup.corner(v > 0 ? v - 1 : seen + v, index);
      }
      soup.end();
    }
    // Texture coordinates, normals, groups, materials, lines and the like leave the surface as it is.
  }
  return soup.finish();
}

// [ST][C][N][4][n]OFF: the letters before OFF say what each point's line carries besides x y z
// (texture coordinates, a colour, a normal); all of it past x y z is skipped. 4 and n
// (other dimensions) are refused.
bool is_off_keyword(std::string_view k) {
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF") return false;
  for (char c : k.substr(0, k.size() - 3)) {
    if (c != 'S' && c != 'T' && c != 'C' && c != 'N') return false;
  }
  return true;
}

PolygonSoup read_off(std::string_view text, const std::string& path) {
  io::LineReader in(text, path, '#');
  const std::string_view keyword = in.next("the OFF keyword");
  if (!is_off_keyword(keyword)) {
    in.fail("expected OFF (or COFF, NOFF, STOFF...), found " + io::quoted(keyword) +
            (keyword.find("OFF") != std::string_view::npos ? " (4OFF and nOFF, other dimensions, are not read)" : ""));
  }
  if (io::iequals(in.peek(), "BINARY")) in.fail("binary OFF is not read; write the surface as ASCII OFF");
  const std::uint64_t np = in.read_count("point", 3, kMaxSoupItems);
  const std::uint64_t nf = in.read_count("polygon", 4, kMaxSoupItems);
  in.read_count("edge", 0, kMaxSoupItems);  // an edge count, unused
  in.skip_line();
  SoupBuilder soup(path);
  for (std::uint64_t i = 0; i < np; ++i) {
    const double x = in.read_double("point x"), y = in.read_double("point y"), z = in.read_double("point z");
    soup.add_point(x, y, z);
    in.rest_of_line();  // a colour, a normal, texture coordinates
  }
  for (std::uint64_t f = 0; f < nf; ++f) {
    const std::int64_t k = in.read_int("polygon size");
    soup.begin(in.line());
    if (k < 3) {
      in.fail("polygon " + std::to_string(f + 1) + " has " + std::to_string(k) + " corners (at least 3 needed)");
    }
    if (static_cast<std::uint64_t>(k) > (in.bytes_left() + 1) / 2) {
      in.fail("polygon " + std::to_string(f + 1) + " claims " + std::to_string(k) +
              " corners, more than the file holds");
    }
    for (std::int64_t j = 0; j < k; ++j) {
      const std::int64_t v = in.read_int("point index");
      soup.corner(v, std::to_string(v));
    }
    soup.end();
    in.rest_of_line();  // a colour
  }
  if (!in.at_end()) {
    in.next("more");  // so that the error names the line of what follows
    in.fail("more than the " + std::to_string(nf) + " polygons the header declares");
  }
  return soup.finish();
}

// STL corners are repeated per facet: corners at the same coordinates (bit for bit, -0 as 0)
// are one point, numbered in order of first appearance.
class PointMerger {
 public:
  explicit PointMerger(SoupBuilder& soup) : soup_(soup) {}
  std::int64_t id_of(double x, double y, double z) {
    const Key key{bits(x), bits(y), bits(z)};
    const auto [it, added] = ids_.try_emplace(key, ids_.size());
    if (added) soup_.add_point(x, y, z);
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

std::string corner_text(double x, double y, double z) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.9g, %.9g, %.9g)", x, y, z);
  return text;
}

PolygonSoup read_stl_ascii(std::string_view text, const std::string& path) {
  io::LineReader in(text, path);
  SoupBuilder soup(path);
  PointMerger merger(soup);
  const auto expect = [&](std::string_view word) {
    const std::string_view t = in.next(std::string(word));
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
      for (int k = 0; k < 3; ++k) in.read_double("normal");
      expect("outer");
      expect("loop");
      for (;;) {
        const std::string_view v = in.next("vertex or endloop");
        if (io::iequals(v, "endloop")) break;
        if (!io::iequals(v, "vertex")) in.fail("expected vertex or endloop, found " + io::quoted(v));
        const double x = in.read_double("vertex x"), y = in.read_double("vertex y"), z = in.read_double("vertex z");
        soup.corner(merger.id_of(x, y, z), corner_text(x, y, z));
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

PolygonSoup read_stl_binary(std::string_view bytes, const std::string& path) {
  const std::uint64_t n = stl_triangle_count(bytes);
  if (bytes.size() != kStlHeaderBytes + kStlFacetBytes * n) {
    throw ParseError::at_byte(path, 80,
                              "binary STL header declares " + std::to_string(n) + " triangles, which take " +
                                  std::to_string(kStlHeaderBytes + kStlFacetBytes * n) + " bytes, but the file has " +
                                  std::to_string(bytes.size()));
  }
  if (n > kMaxSoupItems / 2) {
    throw ParseError::at_byte(
        path, 80,
        "binary STL of " + std::to_string(n) + " triangles exceeds the limit of " + std::to_string(kMaxSoupItems / 2));
  }
  SoupBuilder soup(path);
  soup.use_byte_positions();
  PointMerger merger(soup);
  for (std::uint64_t t = 0; t < n; ++t) {
    const std::size_t at = kStlHeaderBytes + kStlFacetBytes * t;
    soup.begin(at);
    for (int c = 0; c < 3; ++c) {
      const char* p = bytes.data() + at + 12 + 12 * c;  // after the normal
      const double x = little_endian_float(p), y = little_endian_float(p + 4), z = little_endian_float(p + 8);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        throw ParseError::at_byte(path, at + 12 + 12 * c,
                                  "triangle " + std::to_string(t + 1) + " has a corner that is not finite");
      }
      soup.corner(merger.id_of(x, y, z), corner_text(x, y, z));
    }
    soup.end();
  }
  return soup.finish();
}

// Binary when the size matches the triangle count at byte 80 (binary files may start with
// "solid" too), or when a byte no text holds occurs (a NUL, a control character: a binary file
// cut short); ASCII when the text starts with "solid".
PolygonSoup read_stl(std::string_view bytes, const std::string& path) {
  if (bytes.size() >= kStlHeaderBytes && bytes.size() == kStlHeaderBytes + kStlFacetBytes * stl_triangle_count(bytes)) {
    return read_stl_binary(bytes, path);
  }
  const bool text = std::none_of(bytes.begin(), bytes.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 && !io::is_separator(c);
  });
  std::size_t i = 0;
  while (i < bytes.size() && io::is_separator(bytes[i])) ++i;
  if (text && io::istarts_with(bytes.substr(i), "solid")) return read_stl_ascii(bytes, path);
  if (bytes.size() < kStlHeaderBytes) {
    throw ParseError::in_file(path,
                              "not an STL file: not ASCII STL (text starting with 'solid') and shorter than "
                              "the 84-byte header of a binary STL");
  }
  return read_stl_binary(bytes, path);
}

}  // namespace

std::string PolygonSoup::position_of(std::size_t p) const {
  return byte_positions ? path + ": byte " + std::to_string(where[p]) + ": "
                        : path + ":" + std::to_string(where[p]) + ": ";
}

bool soup_format_of(const std::filesystem::path& path, SoupFormat& format) {
  const std::string ext = path.extension().string();
  if (io::iequals(ext, ".obj"))
    format = SoupFormat::kObj;
  else if (io::iequals(ext, ".off"))
    format = SoupFormat::kOff;
  else if (io::iequals(ext, ".stl"))
    format = SoupFormat::kStl;
  else
    return false;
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
