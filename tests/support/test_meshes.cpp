#include "support/test_meshes.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <unistd.h>

namespace hexproof::testing {

HexMesh single_hex() {
  HexMesh m;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (auto& p : c) m.add_vertex(p[0], p[1], p[2]);
  m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  return m;
}

HexMesh hex_ring(int n) {
  // Ring vertex (s, r, k): angle step s, radius r in {1, 2}, height k in {0, 1}.
  HexMesh m;
  for (int s = 0; s < n; ++s) {
    const double a = 2 * std::numbers::pi * s / n;
    for (int k = 0; k < 2; ++k) {
      for (int r = 1; r <= 2; ++r) m.add_vertex(r * std::cos(a), r * std::sin(a), k);
    }
  }
  auto id = [n](int s, int r, int k) { return static_cast<std::uint32_t>(((s % n) * 2 + k) * 2 + (r - 1)); };
  for (int s = 0; s < n; ++s) {
    // Local x = radial (inner -> outer), y = angular, z = height: right-handed.
    m.add_hex({id(s, 1, 0), id(s, 2, 0), id(s + 1, 2, 0), id(s + 1, 1, 0), id(s, 1, 1), id(s, 2, 1), id(s + 1, 2, 1),
               id(s + 1, 1, 1)});
  }
  return m;
}

HexMesh doublet() {
  // Hex B shares both faces of A at edge {2,6} (A's x+ {1,2,6,5} and y+ {3,7,6,2}), so the
  // edge {2,6} is interior with valence 2. No straight-edged embedding is valid; this mesh is
  // for combinatorics only. B puts A's vertex 2 at its local 0 and 6 at its local 4, so the
  // shared faces are B's local faces 2 and 0, traversed opposite to A's (consistent).
  HexMesh m = single_hex();
  m.add_vertex(-1, -1, 0);  // 8
  m.add_vertex(-1, -1, 1);  // 9
  m.add_hex({2, 1, 8, 3, 6, 5, 9, 7});
  return m;
}

HexMesh translated(HexMesh m, double dx, double dy, double dz) {
  for (std::size_t i = 0; i < m.coords.size(); i += 3) {
    m.coords[i] += dx;
    m.coords[i + 1] += dy;
    m.coords[i + 2] += dz;
  }
  return m;
}

HexMesh glued(const HexMesh& a, const HexMesh& b,
              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& identify) {
  HexMesh m = a;
  std::vector<std::uint32_t> map(b.vertex_count(), 0xFFFFFFFFu);
  for (const auto& [va, vb] : identify) map.at(vb) = va;
  for (VertexId v : b.vertices()) {
    if (map[v.value] != 0xFFFFFFFFu) continue;
    map[v.value] = static_cast<std::uint32_t>(m.vertex_count());
    const Point3 p = b.point(v);
    m.add_vertex(p.x, p.y, p.z);
  }
  for (std::uint32_t id : b.hex_vertices) m.hex_vertices.push_back(map[id]);
  return m;
}

HexMesh cubes_sharing_vertex() { return glued(single_hex(), translated(single_hex(), 1, 1, 1), {{6, 0}}); }

HexMesh cubes_sharing_edge() { return glued(single_hex(), translated(single_hex(), 1, 1, 0), {{2, 0}, {6, 4}}); }

HexMesh three_hexes_on_one_face() {
  HexMesh m = single_hex();
  for (int copy = 0; copy < 2; ++copy) {
    const std::uint32_t base = static_cast<std::uint32_t>(m.vertex_count());
    // Bottom square of this copy, in the cube's numbering order 0, 1, 2, 3.
    const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (auto& p : xy) m.add_vertex(p[0], p[1], -1.0 - copy);
    m.add_hex({base + 0, base + 1, base + 2, base + 3, 0, 1, 2, 3});
  }
  return m;
}

HexMesh star_from_link(const std::vector<LinkTriangle>& link) {
  std::uint32_t link_vertices = 0;
  for (const LinkTriangle& t : link) {
    for (std::uint32_t v : t.vertices) link_vertices = std::max(link_vertices, v + 1);
  }
  // Mesh vertices: 0 centre, 1.. link vertices, then one per link edge, then one per triangle.
  std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>> by_ends;  // ends -> mesh vertex
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_label;                           // label -> mesh vertex
  std::uint32_t next = 1 + link_vertices;
  auto edge_vertex = [&](std::uint32_t a, std::uint32_t b, std::uint32_t label) {
    if (label == LinkTriangle::kByEnds) {
      const std::pair<std::uint32_t, std::uint32_t> key{std::min(a, b), std::max(a, b)};
      for (const auto& [k, v] : by_ends) {
        if (k == key) return v;
      }
      by_ends.push_back({key, next});
      return next++;
    }
    for (const auto& [k, v] : by_label) {
      if (k == label) return v;
    }
    by_label.push_back({label, next});
    return next++;
  };
  HexMesh m;
  std::vector<std::array<std::uint32_t, 8>> hexes;
  for (const LinkTriangle& t : link) {
    const std::uint32_t n0 = 1 + t.vertices[0], n1 = 1 + t.vertices[1], n2 = 1 + t.vertices[2];
    const std::uint32_t f01 = edge_vertex(t.vertices[0], t.vertices[1], t.edges[0]);
    const std::uint32_t f12 = edge_vertex(t.vertices[1], t.vertices[2], t.edges[1]);
    const std::uint32_t f20 = edge_vertex(t.vertices[2], t.vertices[0], t.edges[2]);
    hexes.push_back({0, n0, f01, n1, n2, f20, 0, f12});  // corner 6 filled below
  }
  for (auto& h : hexes) h[6] = next++;
  for (std::uint32_t v = 0; v < next; ++v) m.add_vertex(0, 0, 0);
  for (const auto& h : hexes) m.add_hex(h);
  return m;
}

std::vector<LinkTriangle> octahedron_link() {
  // Link vertices: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z; one triangle per octant, outward.
  std::vector<LinkTriangle> out;
  for (int sx = 0; sx < 2; ++sx) {
    for (int sy = 0; sy < 2; ++sy) {
      for (int sz = 0; sz < 2; ++sz) {
        const std::uint32_t x = sx, y = 2 + sy, z = 4 + sz;
        const bool positive = ((sx + sy + sz) % 2) == 0;  // an even number of minus signs
        out.push_back({positive ? std::array{x, y, z} : std::array{x, z, y}});
      }
    }
  }
  return out;
}

std::vector<LinkTriangle> torus_link() {
  std::vector<LinkTriangle> out;
  for (std::uint32_t i = 0; i < 7; ++i) {
    out.push_back({{i, (i + 1) % 7, (i + 3) % 7}});
    out.push_back({{i, (i + 3) % 7, (i + 2) % 7}});
  }
  return out;
}

std::filesystem::path source_dir() { return std::filesystem::path(HEXPROOF_SOURCE_DIR); }
std::filesystem::path shipped_corpus() { return source_dir() / "corpus"; }
std::filesystem::path shared_corpus() { return std::filesystem::path(HEXPROOF_SHARED_CORPUS); }
// A fresh clone may lack the shared corpus, and its tests then skip; where it must be there (CI
// sets HEXPROOF_REQUIRE_SHARED_CORPUS), its absence fails the asking test instead.
bool shared_corpus_present() {
  const bool present = std::filesystem::exists(shared_corpus() / "MANIFEST.tsv");
  if (!present && std::getenv("HEXPROOF_REQUIRE_SHARED_CORPUS") != nullptr)
    ADD_FAILURE() << "the shared corpus is required (HEXPROOF_REQUIRE_SHARED_CORPUS) but "
                  << shared_corpus() << " has no MANIFEST.tsv";
  return present;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("hexproof_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path;
}

std::vector<std::filesystem::path> corpus_meshes(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".mesh" || ext == ".vtk" || ext == ".vtu" || ext == ".ovm"))
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hexproof::testing
