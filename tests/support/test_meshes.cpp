#include "support/test_meshes.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <unistd.h>

namespace hexproof::testing {

HexMesh single_hex() {
  HexMesh m;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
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
    m.add_hex({id(s, 1, 0), id(s, 2, 0), id(s + 1, 2, 0), id(s + 1, 1, 0),
               id(s, 1, 1), id(s, 2, 1), id(s + 1, 2, 1), id(s + 1, 1, 1)});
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

std::filesystem::path shipped_corpus() { return std::filesystem::path(HEXPROOF_SOURCE_DIR) / "corpus"; }
std::filesystem::path shared_corpus() { return std::filesystem::path(HEXPROOF_SHARED_CORPUS); }
bool shared_corpus_present() { return std::filesystem::exists(shared_corpus() / "MANIFEST.tsv"); }

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("hexproof_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path;
}

}  // namespace hexproof::testing
