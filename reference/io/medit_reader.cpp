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

}  // namespace

ReadResult read_medit(std::string_view text, const std::string& path) {
  // Binary .meshb starts with the 32-bit code 1 in either byte order.
  if (text.size() >= 4 &&
      (text.substr(0, 4) == std::string_view("\1\0\0\0", 4) || text.substr(0, 4) == std::string_view("\0\0\0\1", 4))) {
    throw ParseError::at_byte(path, 0, "binary Medit (.meshb) is not supported; convert it to ASCII .mesh");
  }
  LineReader in(text, path, '#');
  ReadResult result;
  result.info.format = MeshFormat::kMedit;
  HexMesh& mesh = result.mesh;

  std::optional<std::int64_t> version;
  std::optional<std::int64_t> dimension;
  std::uint64_t vertices_line = 0, hexahedra_line = 0;
  bool hexes_unchecked = false;  // Hexahedra came before Vertices: check indices at the end
  RawTags raw_tags;

  while (!in.at_end()) {
    const std::string_view keyword = in.next("a keyword");
    if (looks_numeric(keyword)) {
      in.fail("expected a Medit keyword, found " + quoted(keyword) +
              " (does a section hold more items than its count says?)");
    }
    if (!version) {
      if (!iequals(keyword, "MeshVersionFormatted")) {
        in.fail("not a Medit .mesh file: expected MeshVersionFormatted, found " + quoted(keyword));
      }
      version = in.read_int("MeshVersionFormatted");
      if (*version < 0 || *version > 4) {
        in.fail("unsupported MeshVersionFormatted " + std::to_string(*version) + " (expected 0 to 4)");
      }
      continue;
    }
    if (iequals(keyword, "MeshVersionFormatted")) in.fail("second MeshVersionFormatted");
    if (iequals(keyword, "End")) break;

    if (iequals(keyword, "Dimension")) {
      if (dimension) in.fail("second Dimension");
      dimension = in.read_int("Dimension");
      if (*dimension != 3) {
        in.fail("Dimension " + std::to_string(*dimension) + " is not supported (hexproof reads 3D meshes)");
      }
      continue;
    }

    if (iequals(keyword, "Vertices")) {
      if (vertices_line != 0)
        in.fail("second Vertices section (the first is at line " + std::to_string(vertices_line) + ")");
      if (!dimension) in.fail("Vertices before Dimension");
      vertices_line = in.line();
      const std::uint64_t n = in.read_count("Vertices", 4, kMaxVertices);
      mesh.coords.reserve(3 * n);
      for (std::uint64_t i = 0; i < n; ++i) {
        const double x = in.read_double("vertex coordinate");
        const double y = in.read_double("vertex coordinate");
        const double z = in.read_double("vertex coordinate");
        in.read_int("vertex reference");
        mesh.add_vertex(x, y, z);
      }
      continue;
    }

    if (iequals(keyword, "Hexahedra") || iequals(keyword, "Hexaedra")) {
      if (hexahedra_line != 0) {
        in.fail("second Hexahedra section (the first is at line " + std::to_string(hexahedra_line) + ")");
      }
      hexahedra_line = in.line();
      const std::uint64_t n = in.read_count("Hexahedra", 9, kMaxHexes);
      const std::uint64_t nv = mesh.vertex_count();
      hexes_unchecked = vertices_line == 0;
      mesh.hex_vertices.reserve(8 * n);
      for (std::uint64_t h = 0; h < n; ++h) {
        for (int k = 0; k < 8; ++k) {
          const std::int64_t v = in.read_int("hex vertex");
          if (v < 1 || (!hexes_unchecked && static_cast<std::uint64_t>(v) > nv)) {
            in.fail("hex " + std::to_string(h + 1) + " references vertex " + std::to_string(v) +
                    (hexes_unchecked ? std::string(" (Medit vertex numbers start at 1)")
                                     : " but the file has " + std::to_string(nv) + " vertices"));
          }
          if (static_cast<std::uint64_t>(v) > kMaxVertices) {
            in.fail("hex " + std::to_string(h + 1) + " references vertex " + std::to_string(v) +
                    ", beyond the limit of " + std::to_string(kMaxVertices) + " vertices");
          }
          mesh.hex_vertices.push_back(static_cast<std::uint32_t>(v - 1));
        }
        in.read_int("hex reference");
      }
      continue;
    }

    const Section* section = find_section(keyword);
    if (section == nullptr) {
      in.fail("unknown Medit keyword " + quoted(keyword) + " (its layout is unknown, so it cannot be skipped)");
    }
    const std::uint64_t line = in.line();
    switch (section->kind) {
      case SectionKind::kSkipLine: {
        // The string is on the keyword's line or, usually, on the next one.
        const std::string_view rest = in.rest_of_line();
        if (rest.find_first_not_of(" \t\r\v\f") == std::string_view::npos && !in.at_end()) in.rest_of_line();
        result.info.skipped.push_back(std::string(section->name));
        break;
      }
      case SectionKind::kSkipNoCount:
        for (std::uint32_t k = 0; k < section->tokens_per_item; ++k) in.next(section->name);
        result.info.skipped.push_back(std::string(section->name));
        break;
      case SectionKind::kSkip:
      case SectionKind::kVolume: {
        const std::uint64_t n = in.read_count(section->name, section->tokens_per_item, kMaxHexes * 64);
        if (section->kind == SectionKind::kVolume && n > 0) {
          in.fail_at_line(line, "the mesh has " + std::to_string(n) + " " + std::string(section->name) + " (" +
                                    std::string(section->cell) +
                                    " cells): hexproof reads all-hex meshes only, non-hex volume cells are "
                                    "refused, not skipped");
        }
        std::vector<std::uint64_t>* tags = raw_tags.sink(section->name);
        for (std::uint64_t i = 0; i < n * section->tokens_per_item; ++i) {
          const std::string_view token = in.next(section->name);
          if (!looks_numeric(token)) {
            in.fail("expected a number in section " + std::string(section->name) + " (declared at line " +
                    std::to_string(line) + "), found " + quoted(token));
          }
          if (tags) tags->push_back(index_or_zero(token));
        }
        result.info.skipped.push_back(std::string(section->name) + " (" + std::to_string(n) + ")");
        break;
      }
    }
  }

  if (!version) throw ParseError::in_file(path, "empty file: expected MeshVersionFormatted");
  if (vertices_line == 0) throw ParseError::in_file(path, "no Vertices section");
  if (hexahedra_line == 0) {
    throw ParseError::in_file(path, "no Hexahedra section (hexproof reads all-hex meshes)");
  }
  if (hexes_unchecked) {
    const std::uint64_t nv = mesh.vertex_count();
    for (std::size_t i = 0; i < mesh.hex_vertices.size(); ++i) {
      if (mesh.hex_vertices[i] >= nv) {
        throw ParseError::at_line(path, hexahedra_line,
                                  "hex " + std::to_string(i / 8 + 1) + " references vertex " +
                                      std::to_string(std::uint64_t{mesh.hex_vertices[i]} + 1) + " but the file has " +
                                      std::to_string(nv) + " vertices");
      }
    }
  }
  mesh.feature_tags = feature_tags(raw_tags, mesh.vertex_count());
  result.info.format_detail = "medit " + std::to_string(*version);
  return result;
}

}  // namespace hexproof::io
