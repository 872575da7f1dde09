#include "reference/io/medit_reader.h"

#include <array>
#include <charconv>
#include <optional>
#include <vector>

#include "reference/io/line_reader.h"
#include "reference/mesh/errors.h"

namespace hexproof::io {
namespace {

enum class SectionKind {
  kSkip,         // tokens_per_item tokens per item, counted
  kSkipNoCount,  // tokens_per_item tokens, no count
  kSkipLine,     // a string on the next line (Identifier, Geometry)
  kVolume,       // non-hex volume cells: refused when non-empty
};

struct Section {
  std::string_view name;
  SectionKind kind;
  std::uint32_t tokens_per_item;
  std::string_view cell;  // for kVolume: what one cell is called in messages
};

// Keywords of the Medit / libMeshb ASCII format and their layout (dimension 3).
constexpr Section kSections[] = {
    {"Edges", SectionKind::kSkip, 3, {}},
    {"Triangles", SectionKind::kSkip, 4, {}},
    {"Quadrilaterals", SectionKind::kSkip, 5, {}},
    {"Quads", SectionKind::kSkip, 5, {}},
    {"Corners", SectionKind::kSkip, 1, {}},
    {"Ridges", SectionKind::kSkip, 1, {}},
    {"RequiredVertices", SectionKind::kSkip, 1, {}},
    {"RequiredEdges", SectionKind::kSkip, 1, {}},
    {"RequiredTriangles", SectionKind::kSkip, 1, {}},
    {"RequiredQuadrilaterals", SectionKind::kSkip, 1, {}},
    {"TangentAtEdgeVertices", SectionKind::kSkip, 3, {}},
    {"NormalAtVertices", SectionKind::kSkip, 2, {}},
    {"NormalAtTriangleVertices", SectionKind::kSkip, 3, {}},
    {"NormalAtQuadrilateralVertices", SectionKind::kSkip, 4, {}},
    {"TangentAtVertices", SectionKind::kSkip, 2, {}},
    {"Normals", SectionKind::kSkip, 3, {}},
    {"Tangents", SectionKind::kSkip, 3, {}},
    {"EdgesP2", SectionKind::kSkip, 4, {}},
    {"TrianglesP2", SectionKind::kSkip, 7, {}},
    {"QuadrilateralsQ2", SectionKind::kSkip, 10, {}},
    {"SubDomainFromGeom", SectionKind::kSkip, 3, {}},
    {"SubDomainFromMesh", SectionKind::kSkip, 4, {}},
    {"VerticesOnGeometricVertices", SectionKind::kSkip, 2, {}},
    {"VerticesOnGeometricEdges", SectionKind::kSkip, 4, {}},
    {"VerticesOnGeometricTriangles", SectionKind::kSkip, 5, {}},
    {"VerticesOnGeometricQuadrilaterals", SectionKind::kSkip, 5, {}},
    {"VertexOnGeometricVertex", SectionKind::kSkip, 2, {}},
    {"VertexOnGeometricEdge", SectionKind::kSkip, 3, {}},
    {"EdgesOnGeometricEdges", SectionKind::kSkip, 2, {}},
    {"EdgeOnGeometricEdge", SectionKind::kSkip, 2, {}},
    {"TrianglesOnGeometricTriangles", SectionKind::kSkip, 2, {}},
    {"TrianglesOnGeometricQuadrilaterals", SectionKind::kSkip, 2, {}},
    {"QuadrilateralsOnGeometricTriangles", SectionKind::kSkip, 2, {}},
    {"QuadrilateralsOnGeometricQuadrilaterals", SectionKind::kSkip, 2, {}},
    {"PeriodicVertices", SectionKind::kSkip, 2, {}},
    {"PeriodicEdges", SectionKind::kSkip, 2, {}},
    {"PeriodicTriangles", SectionKind::kSkip, 2, {}},
    {"PeriodicQuadrilaterals", SectionKind::kSkip, 2, {}},
    {"AngleOfCornerBound", SectionKind::kSkipNoCount, 1, {}},
    {"Iterations", SectionKind::kSkipNoCount, 1, {}},
    {"Time", SectionKind::kSkipNoCount, 1, {}},
    {"BoundingBox", SectionKind::kSkipNoCount, 6, {}},
    {"Identifier", SectionKind::kSkipLine, 0, {}},
    {"Geometry", SectionKind::kSkipLine, 0, {}},
    {"Tetrahedra", SectionKind::kVolume, 5, "tetrahedron"},
    {"TetrahedraP2", SectionKind::kVolume, 11, "quadratic tetrahedron"},
    {"Prisms", SectionKind::kVolume, 7, "prism"},
    {"PrismsP2", SectionKind::kVolume, 19, "quadratic prism"},
    {"Pyramids", SectionKind::kVolume, 6, "pyramid"},
    {"PyramidsP2", SectionKind::kVolume, 15, "quadratic pyramid"},
    {"HexahedraQ2", SectionKind::kVolume, 28, "quadratic (27-node) hexahedron"},
    {"Polyhedra", SectionKind::kVolume, 1, "polyhedron"},
};

const Section* find_section(std::string_view keyword) {
  for (const auto& s : kSections) {
    if (iequals(s.name, keyword)) return &s;
  }
  return nullptr;
}

bool looks_numeric(std::string_view token) {
  const char c = token.empty() ? '\0' : token[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

// The numbers of the feature-tag sections (Edges, Ridges, Corners), kept while skipping them.
struct RawTags {
  std::vector<std::uint64_t> edges, ridges, corners;  // every token; 0 for one that is no index
  std::vector<std::uint64_t>* sink(std::string_view name) {
    if (name == "Edges") return &edges;
    if (name == "Ridges") return &ridges;
    if (name == "Corners") return &corners;
    return nullptr;
  }
};

std::uint64_t index_or_zero(std::string_view token) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  return r.ec == std::errc() && r.ptr == token.data() + token.size() ? v : 0;
}

// Tags as vertex pairs and corners: with a Ridges section the edges it lists, otherwise every
// Edges entry. Entries naming no vertex (or no edge) of the file are dropped and counted, never
// an error, since the mesh itself does not depend on them.
std::optional<FeatureTagSet> feature_tags(const RawTags& raw, std::uint64_t nv) {
  if (raw.edges.empty() && raw.ridges.empty() && raw.corners.empty()) return std::nullopt;
  FeatureTagSet tags;
  auto vertex_ok = [&](std::uint64_t v) { return v >= 1 && v <= nv; };
  const std::size_t n_edges = raw.edges.size() / 3;
  auto edge_ok = [&](std::size_t i) {
    const std::uint64_t a = raw.edges[3 * i], b = raw.edges[3 * i + 1];
    return vertex_ok(a) && vertex_ok(b) && a != b;
  };
  auto push_edge = [&](std::size_t i) {
    tags.edges.push_back(
        {static_cast<std::uint32_t>(raw.edges[3 * i] - 1), static_cast<std::uint32_t>(raw.edges[3 * i + 1] - 1)});
  };
  if (!raw.ridges.empty()) {
    for (std::uint64_t r : raw.ridges) {
      if (r >= 1 && r <= n_edges && edge_ok(r - 1)) {
        push_edge(r - 1);
      } else {
        ++tags.dropped;
      }
    }
  } else {
    for (std::size_t i = 0; i < n_edges; ++i) {
      if (edge_ok(i)) {
        push_edge(i);
      } else {
        ++tags.dropped;
      }
    }
  }
  for (std::uint64_t c : raw.corners) {
    if (vertex_ok(c)) {
      tags.corners.push_back(static_cast<std::uint32_t>(c - 1));
    } else {
      ++tags.dropped;
    }
  }
  return tags;
}

// What a parse collects: a hex mesh (read_medit) or a quad surface (read_medit_quads).
enum class Target { kHexMesh, kQuadSurface };

// One pass over the sections of a Medit file. The header, Dimension, Vertices and the skipped
// sections are read alike for both targets; Hexahedra and Quadrilaterals are read by the target
// that wants them and skipped (counted) by the other.
class MeditParser {
 public:
  MeditParser(std::string_view text, const std::string& path, Target target)
      : in_(text, path, '#'), path_(path), target_(target) {
    result_.info.format = MeshFormat::kMedit;
  }

  void parse() {
    refuse_binary();
    while (!in_.at_end()) {
      const std::string_view keyword = in_.next("a keyword");
      if (looks_numeric(keyword)) {
        in_.fail("expected a Medit keyword, found " + quoted(keyword) +
                 " (does a section hold more items than its count says?)");
      }
      if (!version_) {
        read_version(keyword);
        continue;
      }
      if (iequals(keyword, "MeshVersionFormatted")) in_.fail("second MeshVersionFormatted");
      if (iequals(keyword, "End")) break;
      read_section(keyword);
    }
    check_complete();
  }

  ReadResult& result() { return result_; }
  MeditQuadSurface& quads() { return quads_; }

 private:
  bool wants_hexes() const { return target_ == Target::kHexMesh; }

  // Binary .meshb starts with the 32-bit code 1 in either byte order.
  void refuse_binary() const {
    const std::string_view text = in_.text();
    if (text.size() >= 4 && (text.substr(0, 4) == std::string_view("\1\0\0\0", 4) ||
                             text.substr(0, 4) == std::string_view("\0\0\0\1", 4))) {
      throw ParseError::at_byte(path_, 0, "binary Medit (.meshb) is not supported; convert it to ASCII .mesh");
    }
  }

  void read_version(std::string_view keyword) {
    if (!iequals(keyword, "MeshVersionFormatted")) {
      in_.fail("not a Medit .mesh file: expected MeshVersionFormatted, found " + quoted(keyword));
    }
    version_ = in_.read_int("MeshVersionFormatted");
    if (*version_ < 0 || *version_ > 4) {
      in_.fail("unsupported MeshVersionFormatted " + std::to_string(*version_) + " (expected 0 to 4)");
    }
  }

  void read_section(std::string_view keyword) {
    if (iequals(keyword, "Dimension")) return read_dimension();
    if (iequals(keyword, "Vertices")) return read_vertices();
    if (iequals(keyword, "Hexahedra") || iequals(keyword, "Hexaedra")) {
      if (wants_hexes()) return read_hexahedra();
      return skip_counted(keyword, 9);
    }
    if (target_ == Target::kQuadSurface && (iequals(keyword, "Quadrilaterals") || iequals(keyword, "Quads"))) {
      return read_quadrilaterals();
    }
    if (target_ == Target::kQuadSurface && iequals(keyword, "Triangles")) {
      const std::uint64_t n = in_.read_count("Triangles", 4, kMaxHexes);
      if (n > 0) in_.fail("the surface has " + std::to_string(n) + " triangles; a sweep needs quadrilaterals only");
      return;
    }
    const Section* section = find_section(keyword);
    if (section == nullptr) {
      in_.fail("unknown Medit keyword " + quoted(keyword) + " (its layout is unknown, so it cannot be skipped)");
    }
    skip_section(*section);
  }

  // A hex mesh is 3D; a quad surface may be given in the plane (z = 0).
  void read_dimension() {
    if (dimension_) in_.fail("second Dimension");
    dimension_ = in_.read_int("Dimension");
    const bool planar_ok = target_ == Target::kQuadSurface && *dimension_ == 2;
    if (*dimension_ != 3 && !planar_ok) {
      in_.fail("Dimension " + std::to_string(*dimension_) + " is not supported (hexproof reads 3D meshes" +
               (target_ == Target::kQuadSurface ? std::string(" and 2D or 3D quad surfaces)") : std::string(")")));
    }
  }

  void read_vertices() {
    if (vertices_line_ != 0) {
      in_.fail("second Vertices section (the first is at line " + std::to_string(vertices_line_) + ")");
    }
    if (!dimension_) in_.fail("Vertices before Dimension");
    vertices_line_ = in_.line();
    const auto dim = static_cast<std::uint64_t>(*dimension_);
    const std::uint64_t n = in_.read_count("Vertices", dim + 1, kMaxVertices);
    HexMesh& mesh = result_.mesh;
    mesh.coords.reserve(3 * n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const double x = in_.read_double("vertex coordinate");
      const double y = in_.read_double("vertex coordinate");
      const double z = dim == 3 ? in_.read_double("vertex coordinate") : 0.0;
      in_.read_int("vertex reference");
      mesh.add_vertex(x, y, z);
    }
  }

  // A 1-based vertex number of a cell, checked against the vertices read so far (all of them
  // when the Vertices section came first) and against the id limit; returned 0-based.
  // `cell` and `number` name the cell in a message (built only on failure).
  std::uint32_t read_cell_vertex(const char* what, const char* cell, std::uint64_t number, bool unchecked) {
    const std::int64_t v = in_.read_int(what);
    const std::uint64_t nv = result_.mesh.vertex_count();
    if (v < 1 || (!unchecked && static_cast<std::uint64_t>(v) > nv)) {
      in_.fail(std::string(cell) + " " + std::to_string(number) + " references vertex " + std::to_string(v) +
               (unchecked ? std::string(" (Medit vertex numbers start at 1)")
                          : " but the file has " + std::to_string(nv) + " vertices"));
    }
    if (static_cast<std::uint64_t>(v) > kMaxVertices) {
      in_.fail(std::string(cell) + " " + std::to_string(number) + " references vertex " + std::to_string(v) +
               ", beyond the limit of " + std::to_string(kMaxVertices) + " vertices");
    }
    return static_cast<std::uint32_t>(v - 1);
  }

  void read_hexahedra() {
    if (hexahedra_line_ != 0) {
      in_.fail("second Hexahedra section (the first is at line " + std::to_string(hexahedra_line_) + ")");
    }
    hexahedra_line_ = in_.line();
    const std::uint64_t n = in_.read_count("Hexahedra", 9, kMaxHexes);
    cells_unchecked_ = vertices_line_ == 0;
    HexMesh& mesh = result_.mesh;
    mesh.hex_vertices.reserve(8 * n);
    for (std::uint64_t h = 0; h < n; ++h) {
      for (int k = 0; k < 8; ++k) {
        mesh.hex_vertices.push_back(read_cell_vertex("hex vertex", "hex", h + 1, cells_unchecked_));
      }
      in_.read_int("hex reference");
    }
  }

  void read_quadrilaterals() {
    if (quadrilaterals_line_ != 0) {
      in_.fail("second Quadrilaterals section (the first is at line " + std::to_string(quadrilaterals_line_) + ")");
    }
    quadrilaterals_line_ = in_.line();
    const std::uint64_t n = in_.read_count("Quadrilaterals", 5, kMaxHexes);
    cells_unchecked_ = vertices_line_ == 0;
    quads_.quads.reserve(n);
    quads_.lines.reserve(n);
    for (std::uint64_t q = 0; q < n; ++q) {
      std::array<std::uint32_t, 4> quad{};
      for (auto& v : quad) v = read_cell_vertex("a quadrilateral vertex", "quadrilateral", q + 1, cells_unchecked_);
      quads_.lines.push_back(in_.line());
      in_.read_int("the quadrilateral reference");
      quads_.quads.push_back(quad);
    }
  }

  // A section of another kind of cell, read as numbers and counted.
  void skip_counted(std::string_view name, std::uint32_t tokens_per_item) {
    const std::uint64_t line = in_.line();
    const std::uint64_t n = in_.read_count(name, tokens_per_item, kMaxHexes * 64);
    skip_numbers(name, line, n * tokens_per_item, nullptr);
    result_.info.skipped.push_back(std::string(name) + " (" + std::to_string(n) + ")");
  }

  void skip_numbers(std::string_view name, std::uint64_t line, std::uint64_t count, std::vector<std::uint64_t>* tags) {
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::string_view token = in_.next(name);
      if (!looks_numeric(token)) {
        in_.fail("expected a number in section " + std::string(name) + " (declared at line " + std::to_string(line) +
                 "), found " + quoted(token));
      }
      if (tags) tags->push_back(index_or_zero(token));
    }
  }

  void skip_section(const Section& section) {
    const std::uint64_t line = in_.line();
    switch (section.kind) {
      case SectionKind::kSkipLine: {
        // The string is on the keyword's line or, usually, on the next one.
        const std::string_view rest = in_.rest_of_line();
        if (rest.find_first_not_of(" \t\r\v\f") == std::string_view::npos && !in_.at_end()) in_.rest_of_line();
        result_.info.skipped.push_back(std::string(section.name));
        return;
      }
      case SectionKind::kSkipNoCount:
        for (std::uint32_t k = 0; k < section.tokens_per_item; ++k) in_.next(section.name);
        result_.info.skipped.push_back(std::string(section.name));
        return;
      case SectionKind::kSkip:
      case SectionKind::kVolume: {
        const std::uint64_t n = in_.read_count(section.name, section.tokens_per_item, kMaxHexes * 64);
        if (section.kind == SectionKind::kVolume && n > 0 && wants_hexes()) {
          in_.fail_at_line(line, "the mesh has " + std::to_string(n) + " " + std::string(section.name) + " (" +
                                     std::string(section.cell) +
                                     " cells): hexproof reads all-hex meshes only, non-hex volume cells are "
                                     "refused, not skipped");
        }
        skip_numbers(section.name, line, n * section.tokens_per_item, raw_tags_.sink(section.name));
        result_.info.skipped.push_back(std::string(section.name) + " (" + std::to_string(n) + ")");
        return;
      }
    }
  }

  void check_complete() {
    if (!version_) throw ParseError::in_file(path_, "empty file: expected MeshVersionFormatted");
    if (vertices_line_ == 0) throw ParseError::in_file(path_, "no Vertices section");
    if (wants_hexes() && hexahedra_line_ == 0) {
      throw ParseError::in_file(path_, "no Hexahedra section (hexproof reads all-hex meshes)");
    }
    if (cells_unchecked_) check_late_indices();
    result_.mesh.feature_tags = feature_tags(raw_tags_, result_.mesh.vertex_count());
    result_.info.format_detail = "medit " + std::to_string(*version_);
  }

  // The cells came before the Vertices section: their vertex numbers are checked now, at the
  // line of their section (hexes) or of the cell (quadrilaterals).
  void check_late_indices() const {
    const std::uint64_t nv = result_.mesh.vertex_count();
    const auto refuse = [&](std::uint64_t line, const std::string& cell, std::uint32_t v) {
      throw ParseError::at_line(path_, line,
                                cell + " references vertex " + std::to_string(std::uint64_t{v} + 1) +
                                    " but the file has " + std::to_string(nv) + " vertices");
    };
    const std::vector<std::uint32_t>& hexes = result_.mesh.hex_vertices;
    for (std::size_t i = 0; i < hexes.size(); ++i) {
      if (hexes[i] >= nv) refuse(hexahedra_line_, "hex " + std::to_string(i / 8 + 1), hexes[i]);
    }
    for (std::size_t q = 0; q < quads_.quads.size(); ++q) {
      for (std::uint32_t v : quads_.quads[q]) {
        if (v >= nv) refuse(quads_.lines[q], "quadrilateral " + std::to_string(q + 1), v);
      }
    }
  }

  LineReader in_;
  std::string path_;
  Target target_;
  ReadResult result_;
  MeditQuadSurface quads_;
  RawTags raw_tags_;
  std::optional<std::int64_t> version_, dimension_;
  std::uint64_t vertices_line_ = 0, hexahedra_line_ = 0, quadrilaterals_line_ = 0;
  bool cells_unchecked_ = false;  // cells came before Vertices: check their indices at the end
};

}  // namespace

ReadResult read_medit(std::string_view text, const std::string& path) {
  MeditParser parser(text, path, Target::kHexMesh);
  parser.parse();
  return std::move(parser.result());
}

MeditQuadSurface read_medit_quads(std::string_view text, const std::string& path) {
  MeditParser parser(text, path, Target::kQuadSurface);
  parser.parse();
  MeditQuadSurface surface = std::move(parser.quads());
  surface.points = std::move(parser.result().mesh.coords);
  return surface;
}

}  // namespace hexproof::io
