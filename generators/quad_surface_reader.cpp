// Medit files are read by reference/io's Medit reader, Wavefront .obj by the polygon soup
// reader. Both keep the line of every quad so that an index error names it.
#include "generators/quad_surface_reader.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "generators/polygon_soup_reader.h"
#include "reference/io/file_bytes.h"
#include "reference/io/line_reader.h"
#include "reference/io/medit_reader.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

using u32 = std::uint32_t;

struct RawQuads {
  std::vector<double> points;
  std::vector<std::array<std::int64_t, 4>> quads;  // 0-based, not yet range-checked
  std::vector<std::uint64_t> lines;                // line of each quad
};

// Range checks, repeated corners, and dropping the points no quad uses (kept in file order).
QuadSurface finish(const RawQuads& raw, const std::string& path) {
  const auto np = static_cast<std::int64_t>(raw.points.size() / 3);
  if (raw.quads.empty()) throw ParseError::in_file(path, "no quadrilateral in the file");
  std::vector<u32> new_id(static_cast<std::size_t>(np), 0xFFFFFFFFu);
  for (std::size_t q = 0; q < raw.quads.size(); ++q) {
    for (int i = 0; i < 4; ++i) {
      const std::int64_t v = raw.quads[q][i];
      if (v < 0 || v >= np) {
        throw ParseError::at_line(path, raw.lines[q],
                                  "quadrilateral " + std::to_string(q + 1) + " references vertex " +
                                      std::to_string(v + 1) + " but the file has " + std::to_string(np) + " vertices");
      }
      for (int j = 0; j < i; ++j) {
        if (raw.quads[q][j] == v) {
          throw ParseError::at_line(
              path, raw.lines[q],
              "quadrilateral " + std::to_string(q + 1) + " repeats vertex " + std::to_string(v + 1));
        }
      }
      new_id[static_cast<std::size_t>(v)] = 0;
    }
  }
  QuadSurface s;
  for (std::size_t p = 0; p < new_id.size(); ++p) {
    if (new_id[p] != 0) continue;
    new_id[p] = static_cast<u32>(s.points.size() / 3);
    s.points.insert(s.points.end(), raw.points.begin() + static_cast<std::ptrdiff_t>(3 * p),
                    raw.points.begin() + static_cast<std::ptrdiff_t>(3 * p + 3));
  }
  for (const auto& q : raw.quads) {
    s.quads.push_back({new_id[static_cast<std::size_t>(q[0])], new_id[static_cast<std::size_t>(q[1])],
                       new_id[static_cast<std::size_t>(q[2])], new_id[static_cast<std::size_t>(q[3])]});
  }
  return s;
}

RawQuads from_medit(std::string_view text, const std::string& path) {
  io::MeditQuadSurface medit = io::read_medit_quads(text, path);
  RawQuads raw;
  raw.points = std::move(medit.points);
  raw.lines = std::move(medit.lines);
  raw.quads.reserve(medit.quads.size());
  for (const auto& q : medit.quads) raw.quads.push_back({q[0], q[1], q[2], q[3]});
  return raw;
}

// The .obj soup (generators/polygon_soup_reader.h), whose faces must all be quadrilaterals.
RawQuads from_obj(const PolygonSoup& soup) {
  RawQuads raw;
  raw.points = soup.points;
  for (std::size_t p = 0; p < soup.polygon_count(); ++p) {
    if (soup.size_of(p) != 4) {
      throw ParseError::at_line(
          soup.path, soup.where[p],
          "a face with " + std::to_string(soup.size_of(p)) + " vertices; a sweep needs quadrilaterals only");
    }
    const std::uint32_t* c = &soup.corners[soup.polygon_start[p]];
    raw.quads.push_back({c[0], c[1], c[2], c[3]});
    raw.lines.push_back(soup.where[p]);
  }
  return raw;
}

}  // namespace

QuadSurface read_quad_surface(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string ext = path.extension().string();
  if (io::iequals(ext, ".mesh")) {
    const detail::Buffer<char> bytes = io::read_file_bytes(path, "quad surface");
    return finish(from_medit(std::string_view(bytes.data(), bytes.size()), name), name);
  }
  if (io::iequals(ext, ".obj")) return finish(from_obj(read_polygon_soup(path, SoupFormat::kObj)), name);
  throw ParseError::in_file(name, "unknown quad surface format " + io::quoted(ext) + " (expected .mesh or .obj)");
}

}  // namespace hexproof::generators
