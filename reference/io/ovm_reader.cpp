#include "reference/io/ovm_reader.h"

#include <algorithm>
#include <array>
#include <vector>

#include "reference/io/line_reader.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/reference_cell.h"

namespace hexproof::io {
namespace {

// OpenVolumeMesh lists a cell's half-faces with their normals pointing out of the cell: read
// that way, every hex of the Cylinder.ovm test file comes out with positive volume (see
// tests/io/ovm_reader_test.cpp). Half-edge 2e runs along edge e, 2e+1 against it; half-face
// 2f follows face f's half-edge loop, 2f+1 runs it backwards.
constexpr bool kHalfFacesPointOutward = false;

using Quad = std::array<std::uint32_t, 4>;

// Rebuilds the 8 corners of a hexahedron, in the reference numbering, from its 6 quads given
// with outward normals (counter-clockwise seen from outside). The first quad becomes the
// bottom face z- {0,3,2,1} and its first vertex local 0. Returns an empty string on success,
// otherwise why the quads are not a hexahedron.
std::string hex_from_quads(const std::array<Quad, 6>& quads, std::array<std::uint32_t, 8>& hex) {
  std::array<std::uint32_t, 8> vertices{};
  int n_vertices = 0;
  std::array<std::pair<std::uint32_t, std::uint32_t>, 24> directed{};
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t a = quads[f][k], b = quads[f][(k + 1) % 4];
      for (int j = 0; j < k; ++j) {
        if (quads[f][j] == a) return "one of its faces repeats vertex " + std::to_string(a);
      }
      directed[4 * f + k] = {a, b};
      if (std::find(vertices.begin(), vertices.begin() + n_vertices, a) == vertices.begin() + n_vertices) {
        if (n_vertices == 8) return "its faces have more than 8 vertices";
        vertices[n_vertices++] = a;
      }
    }
  }
  if (n_vertices != 8) return "its faces have " + std::to_string(n_vertices) + " vertices, not 8";
  std::sort(directed.begin(), directed.end());
  for (std::size_t i = 1; i < directed.size(); ++i) {
    if (directed[i] == directed[i - 1]) {
      return "its half-faces are not consistently oriented (edge " + std::to_string(directed[i].first) + "-" +
             std::to_string(directed[i].second) + " is run the same way twice)";
    }
  }
  for (const auto& [a, b] : directed) {
    if (!std::binary_search(directed.begin(), directed.end(), std::make_pair(b, a))) {
      return "its faces do not close up (edge " + std::to_string(a) + "-" + std::to_string(b) + " has one face)";
    }
  }
  const Quad& bottom = quads[0];
  hex[0] = bottom[0];
  hex[3] = bottom[1];
  hex[2] = bottom[2];
  hex[1] = bottom[3];
  for (int k = 0; k < 4; ++k) {
    const std::uint32_t v = hex[k];
    int found = 0;
    for (const auto& [a, b] : directed) {
      if (a == v && std::find(bottom.begin(), bottom.end(), b) == bottom.end()) {
        hex[k + 4] = b;
        ++found;
      }
    }
    if (found != 1) return "vertex " + std::to_string(v) + " does not have exactly one edge leaving the first face";
  }
  // Every reference face must be one of the quads, run the same way.
  std::array<bool, 6> used{};
  for (int f = 0; f < 6; ++f) {
    Quad want;
    for (int k = 0; k < 4; ++k) want[k] = hex[cell::kFaceVertices[f][k]];
    bool matched = false;
    for (int q = 0; q < 6 && !matched; ++q) {
      if (used[q]) continue;
      for (int r = 0; r < 4 && !matched; ++r) {
        bool same = true;
        for (int k = 0; k < 4; ++k) same = same && quads[q][(k + r) % 4] == want[k];
        if (same) {
          used[q] = true;
          matched = true;
        }
      }
    }
    if (!matched) return "its faces do not form a cube";
  }
  return {};
}

void expect_keyword(LineReader& in, std::string_view keyword) {
  const std::string_view token = in.next(keyword);
  if (!iequals(token, keyword)) in.fail("expected " + std::string(keyword) + ", found " + quoted(token));
}

void read_header(LineReader& in) {
  const std::string_view magic = in.at_end() ? std::string_view() : in.next("header");
  if (!iequals(magic, "OVM") || !iequals(in.at_end() ? std::string_view() : in.next("header"), "ASCII")) {
    in.fail("not an OpenVolumeMesh file: expected 'OVM ASCII' on the first line");
  }
}

// The Vertices section into mesh.coords; returns the vertex count.
std::uint64_t read_vertices(LineReader& in, HexMesh& mesh) {
  expect_keyword(in, "Vertices");
  const std::uint64_t nv = in.read_count("Vertices", 3, kMaxVertices);
  mesh.coords.reserve(3 * nv);
  for (std::uint64_t i = 0; i < 3 * nv; ++i) mesh.coords.push_back(in.read_double("vertex coordinate"));
  return nv;
}

// The Edges section: two vertex ids per edge, each checked against the vertex count.
std::vector<std::uint32_t> read_edges(LineReader& in, std::uint64_t nv) {
  expect_keyword(in, "Edges");
  const std::uint64_t ne = in.read_count("Edges", 2, std::uint64_t{1} << 31);
  std::vector<std::uint32_t> edge_vertices;
  edge_vertices.reserve(2 * ne);
  for (std::uint64_t e = 0; e < ne; ++e) {
    for (int k = 0; k < 2; ++k) {
      const std::int64_t v = in.read_int("edge vertex");
      if (v < 0 || static_cast<std::uint64_t>(v) >= nv) {
        in.fail("edge " + std::to_string(e) + " references vertex " + std::to_string(v) + " but the file has " +
                std::to_string(nv) + " vertices");
      }
      edge_vertices.push_back(static_cast<std::uint32_t>(v));
    }
  }
  return edge_vertices;
}

// Face f's vertex loop is loops[offsets[f], offsets[f+1]).
struct FaceLoops {
  std::vector<std::uint64_t> offsets;
  std::vector<std::uint32_t> loops;
  std::uint64_t count() const { return offsets.size() - 1; }
};

// The Faces section: each face's half-edges must chain head to tail and close a loop.
FaceLoops read_faces(LineReader& in, const std::vector<std::uint32_t>& edge_vertices) {
  // Half-edge h = 2e + orientation runs from tail(h) to head(h): edge e's vertices are
  // edge_vertices[2e] and [2e+1], so the tail of h is edge_vertices[h] either way.
  const auto tail = [&](std::uint64_t h) { return edge_vertices[h]; };
  const auto head = [&](std::uint64_t h) { return edge_vertices[h ^ 1]; };
  const std::uint64_t half_edges = edge_vertices.size();
  expect_keyword(in, "Faces");
  const std::uint64_t nf = in.read_count("Faces", 4, std::uint64_t{1} << 31);
  FaceLoops faces;
  faces.offsets.reserve(nf + 1);
  faces.offsets.push_back(0);
  for (std::uint64_t f = 0; f < nf; ++f) {
    const std::int64_t k = in.read_int("face valence");
    if (k < 3) in.fail("face " + std::to_string(f) + " has " + std::to_string(k) + " half-edges (at least 3 needed)");
    if (static_cast<std::uint64_t>(k) > (in.bytes_left() + 1) / 2) {
      in.fail("face " + std::to_string(f) + " claims " + std::to_string(k) + " half-edges, more than the file holds");
    }
    std::uint64_t first = 0, previous = 0;
    for (std::int64_t j = 0; j < k; ++j) {
      const std::int64_t h = in.read_int("half-edge");
      if (h < 0 || static_cast<std::uint64_t>(h) >= half_edges) {
        in.fail("face " + std::to_string(f) + " references half-edge " + std::to_string(h) + " but the file has " +
                std::to_string(half_edges) + " half-edges");
      }
      const auto he = static_cast<std::uint64_t>(h);
      if (j == 0) {
        first = he;
      } else if (head(previous) != tail(he)) {
        in.fail("face " + std::to_string(f) + ": half-edge " + std::to_string(he) + " does not start where half-edge " +
                std::to_string(previous) + " ends");
      }
      faces.loops.push_back(tail(he));
      previous = he;
    }
    if (head(previous) != tail(first)) in.fail("face " + std::to_string(f) + ": its half-edges do not close a loop");
    faces.offsets.push_back(faces.loops.size());
  }
  return faces;
}

// Polyhedron p's j-th half-face as a quad with its outward orientation; fails unless the face
// has 4 sides.
Quad polyhedron_quad(LineReader& in, const FaceLoops& faces, std::uint64_t p, std::uint64_t line) {
  const std::int64_t hf = in.read_int("half-face");
  if (hf < 0 || static_cast<std::uint64_t>(hf) >= 2 * faces.count()) {
    in.fail("polyhedron " + std::to_string(p) + " references half-face " + std::to_string(hf) +
            " but the file has " + std::to_string(2 * faces.count()) + " half-faces");
  }
  const auto f = static_cast<std::uint64_t>(hf) / 2;
  const std::uint64_t begin = faces.offsets[f], size = faces.offsets[f + 1] - begin;
  if (size != 4) {
    in.fail_at_line(line, "polyhedron " + std::to_string(p) + " is not a hexahedron: its face " +
                              std::to_string(f) + " has " + std::to_string(size) + " sides");
  }
  // Half-face 2f+1 runs the loop backwards; flip again if half-faces point inward.
  const bool reversed = ((hf & 1) != 0) != !kHalfFacesPointOutward;
  Quad quad{};
  for (int c = 0; c < 4; ++c) quad[c] = faces.loops[begin + (reversed ? (4 - c) % 4 : c)];
  return quad;
}

// The Polyhedra section: each must be 6 quads that close a hexahedron.
void read_polyhedra(LineReader& in, const FaceLoops& faces, HexMesh& mesh) {
  expect_keyword(in, "Polyhedra");
  const std::uint64_t np = in.read_count("Polyhedra", 2, kMaxHexes);
  mesh.hex_vertices.reserve(8 * np);
  for (std::uint64_t p = 0; p < np; ++p) {
    const std::int64_t k = in.read_int("polyhedron face count");
    const std::uint64_t line = in.line();
    if (k != 6) {
      in.fail("polyhedron " + std::to_string(p) + " has " + std::to_string(k) +
              " faces: not a hexahedron (hexproof reads all-hex meshes only)");
    }
    std::array<Quad, 6> quads;
    for (Quad& quad : quads) quad = polyhedron_quad(in, faces, p, line);
    std::array<std::uint32_t, 8> hex;
    const std::string problem = hex_from_quads(quads, hex);
    if (!problem.empty()) {
      in.fail_at_line(line, "polyhedron " + std::to_string(p) + " is not a hexahedron: " + problem);
    }
    mesh.add_hex(hex);
  }
}

}  // namespace

ReadResult read_ovm(std::string_view text, const std::string& path) {
  if (text.starts_with("OVMB")) {
    throw ParseError::at_byte(path, 0, "binary OpenVolumeMesh (.ovmb) is not supported; save the mesh as ASCII .ovm");
  }
  LineReader in(text, path, '#');
  ReadResult result;
  result.info.format = MeshFormat::kOvm;
  result.info.format_detail = "ovm ascii";
  read_header(in);
  const std::uint64_t nv = read_vertices(in, result.mesh);
  const std::vector<std::uint32_t> edge_vertices = read_edges(in, nv);
  const FaceLoops faces = read_faces(in, edge_vertices);
  read_polyhedra(in, faces, result.mesh);
  if (!in.at_end()) {
    in.next("property");
    result.info.skipped.push_back("properties from line " + std::to_string(in.line()));
  }
  return result;
}

}  // namespace hexproof::io
