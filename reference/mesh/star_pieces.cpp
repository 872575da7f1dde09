#include "reference/mesh/star_pieces.h"

#include <algorithm>

#include "reference/common/union_find.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/reference_cell.h"

using namespace hexproof::detail;

namespace hexproof::detail {

namespace {

constexpr std::array<std::array<std::uint8_t, 3>, 8> make_corner_faces() {
  std::array<std::array<std::uint8_t, 3>, 8> t{};
  for (int c = 0; c < 8; ++c) {
    int n = 0;
    for (int f = 0; f < 6; ++f) {
      for (auto x : cell::kFaceVertices[f]) {
        if (x == c) t[c][n++] = static_cast<std::uint8_t>(f);
      }
    }
  }
  return t;
}
constexpr auto kCornerFaces = make_corner_faces();

// One face through the centre vertex, seen from one corner of the star.
struct FaceUse {
  std::array<std::uint32_t, 4> key;
  std::uint32_t node;  // index of the corner in the vertex's row
  bool operator<(const FaceUse& o) const { return key < o.key || (key == o.key && node < o.node); }
};

// A union-find over the corners of one star, reset per vertex without reallocating.
class StarUnionFind {
 public:
  void reset(std::size_t n) {
    parent_.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b)
      parent_[b] = a;
    else if (b < a)
      parent_[a] = b;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

const std::array<std::uint8_t, 3>& faces_at_corner(int c) { return kCornerFaces[static_cast<std::size_t>(c)]; }

std::array<std::uint32_t, 4> face_key(const HexMesh& mesh, std::uint32_t hex, int local_face) {
  const auto v = mesh.hex(HexId(hex));
  std::array<std::uint32_t, 4> k{};
  for (int i = 0; i < 4; ++i) k[i] = v[cell::kFaceVertices[static_cast<std::size_t>(local_face)][i]];
  std::sort(k.begin(), k.end());
  return k;
}

StarPieces star_pieces(const HexMesh& mesh) {
  StarPieces s;
  const auto& hv = mesh.hex_vertices;
  const std::size_t nv = mesh.vertex_count();
  for (std::size_t i = 0; i < hv.size(); ++i) {
    if (hv[i] >= nv) {
      throw InvalidMeshError("hex " + std::to_string(i / 8) + " references vertex " + std::to_string(hv[i]) +
                             " but the mesh has " + std::to_string(nv) + " vertices");
    }
  }
  s.corners = Csr<std::uint32_t>::build(mesh.vertex_count(), [&](auto emit) {
    for (std::uint32_t i = 0; i < hv.size(); ++i) emit(hv[i], i);
  });
  s.piece.assign(s.corners.total(), 0);
  s.piece_count.assign(mesh.vertex_count(), 0);
  std::vector<FaceUse> uses;
  StarUnionFind uf;
  for (std::size_t v = 0; v < s.corners.size(); ++v) {
    const auto row = s.corners[v];
    if (row.empty()) continue;
    uses.clear();
    uf.reset(row.size());
    for (std::uint32_t i = 0; i < row.size(); ++i) {
      const std::uint32_t hex = row[i] / 8, corner = row[i] % 8;
      if (i > 0 && row[i - 1] / 8 == hex) uf.unite(i - 1, i);  // one hex using v twice
      for (auto f : kCornerFaces[corner]) uses.push_back({face_key(mesh, hex, f), i});
    }
    std::sort(uses.begin(), uses.end());
    for (std::size_t k = 1; k < uses.size(); ++k) {
      if (uses[k].key == uses[k - 1].key) uf.unite(uses[k - 1].node, uses[k].node);
    }
    // Roots are each piece's smallest corner, met in increasing order: number them so.
    const std::size_t base = s.corners.offsets[v];
    std::uint32_t pieces = 0;
    for (std::uint32_t i = 0; i < row.size(); ++i) {
      const std::uint32_t r = uf.find(i);
      s.piece[base + i] = r == i ? pieces++ : s.piece[base + r];
    }
    s.piece_count[v] = pieces;
  }
  return s;
}

}  // namespace hexproof::detail
