// Medit files are read by reference/io's Medit reader; Wavefront .obj here. Both keep the line
// of every quad so that an index error names it.
#include "generators/quad_surface_reader.h"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "reference/io/line_reader.h"
#include "reference/io/medit_reader.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

using u32 = std::uint32_t;

std::string read_bytes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(name.c_str(), "rb"), &std::fclose);
  if (!file) throw ParseError::in_file(name, std::string("cannot open: ") + std::strerror(errno));
  std::string bytes;
  char buffer[1 << 16];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) bytes.append(buffer, got);
  if (std::ferror(file.get())) throw ParseError::in_file(name, std::string("read error: ") + std::strerror(errno));
  return bytes;
}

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

RawQuads read_obj(std::string_view text, const std::string& path) {
  RawQuads raw;
  std::uint64_t line = 0;
  std::size_t pos = 0;
  std::vector<std::string_view> tokens;
  while (pos < text.size()) {
    ++line;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view content = text.substr(pos, end - pos);
    pos = end + 1;
    if (const std::size_t hash = content.find('#'); hash != std::string_view::npos) content = content.substr(0, hash);
    tokens.clear();
    for (std::size_t i = 0; i < content.size();) {
      while (i < content.size() && io::is_separator(content[i])) ++i;
      const std::size_t start = i;
      while (i < content.size() && !io::is_separator(content[i])) ++i;
      if (i > start) tokens.push_back(content.substr(start, i - start));
    }
    if (tokens.empty()) continue;
    if (tokens[0] == "v") {
      if (tokens.size() < 4 || tokens.size() > 5) {
        throw ParseError::at_line(path, line, "a vertex needs x y z (and optionally w)");
      }
      for (int k = 1; k <= 3; ++k) {
        double x = 0;
        if (io::parse_double(tokens[k], x) != io::DoubleParse::kOk || !std::isfinite(x)) {
          throw ParseError::at_line(path, line, "expected a finite coordinate, found " + io::quoted(tokens[k]));
        }
        raw.points.push_back(x);
      }
    } else if (tokens[0] == "f") {
      if (tokens.size() != 5) {
        throw ParseError::at_line(
            path, line,
            "a face with " + std::to_string(tokens.size() - 1) + " vertices; a sweep needs quadrilaterals only");
      }
      std::array<std::int64_t, 4> q{};
      const auto seen = static_cast<std::int64_t>(raw.points.size() / 3);
      for (int k = 0; k < 4; ++k) {
        const std::string_view t = tokens[k + 1];
        const std::string_view index = t.substr(0, t.find('/'));
        std::int64_t v = 0;
        if (!io::parse_int64(index, v) || v == 0) {
          throw ParseError::at_line(path, line, "expected a vertex index, found " + io::quoted(t));
        }
        // Positive indices are 1-based; negative ones count back from the last vertex read.
        q[k] = v > 0 ? v - 1 : seen + v;
        if (v > seen || q[k] < 0) {
          throw ParseError::at_line(path, line,
                                    "face references vertex " + std::string(index) + " but only " +
                                        std::to_string(seen) + " vertices come before it");
        }
      }
      raw.quads.push_back(q);
      raw.lines.push_back(line);
    }
    // Texture coordinates, normals, groups, materials and the like do not change the surface.
  }
  return raw;
}

}  // namespace

QuadSurface read_quad_surface(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string ext = path.extension().string();
  const std::string bytes = read_bytes(path);
  if (io::iequals(ext, ".mesh")) return finish(from_medit(bytes, name), name);
  if (io::iequals(ext, ".obj")) return finish(read_obj(bytes, name), name);
  throw ParseError::in_file(name, "unknown quad surface format " + io::quoted(ext) + " (expected .mesh or .obj)");
}

}  // namespace hexproof::generators
