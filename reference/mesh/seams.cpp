#include "reference/mesh/seams.h"

#include <algorithm>

#include "reference/mesh/reference_cell.h"
#include "reference/mesh/star_pieces.h"

namespace hexproof {
using detail::face_key;
using detail::faces_at_corner;
using detail::StarPieces;
using detail::star_pieces;

namespace {

// One face through edge (centre, far), seen from one corner of the centre's star.
struct EdgeFaceUse {
  std::uint32_t far;
  std::array<std::uint32_t, 4> key;
  std::uint32_t node;
  bool operator<(const EdgeFaceUse& o) const {
    if (far != o.far) return far < o.far;
    if (key != o.key) return key < o.key;
    return node < o.node;
  }
};

// Union-find over one star's corners whose touched entries are reset after each edge, so that
// the edges of a vertex cost their own size only.
class TouchedUnionFind {
 public:
  void grow(std::size_t n) {
    while (parent_.size() < n) parent_.push_back(static_cast<std::uint32_t>(parent_.size()));
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    touched_.push_back(std::max(a, b));
    parent_[std::max(a, b)] = std::min(a, b);
  }
  void clear() {
    for (auto x : touched_) parent_[x] = x;
    touched_.clear();
  }

 private:
  std::vector<std::uint32_t> parent_, touched_;
};

// Appends the edges (v, w), w > v, whose hexes at v form two or more fans.
void seam_edges_at(const HexMesh& mesh, std::uint32_t v, std::span<const std::uint32_t> row,
                   std::vector<EdgeFaceUse>& uses, TouchedUnionFind& uf, SeamReport& out) {
  uses.clear();
  for (std::uint32_t i = 0; i < row.size(); ++i) {
    const std::uint32_t hex = row[i] / 8;
    const int corner = static_cast<int>(row[i] % 8);
    const auto hv = mesh.hex(HexId(hex));
    for (auto n : cell::kCornerNeighbours[static_cast<std::size_t>(corner)]) {
      const std::uint32_t w = hv[n];
      if (w <= v) continue;
      for (auto f : faces_at_corner(corner)) {
        const auto& fv = cell::kFaceVertices[f];
        if (std::find(fv.begin(), fv.end(), n) != fv.end()) uses.push_back({w, face_key(mesh, hex, f), i});
      }
    }
  }
  std::sort(uses.begin(), uses.end());
  uf.grow(row.size());
  for (std::size_t a = 0; a < uses.size();) {
    std::size_t b = a;
    while (b < uses.size() && uses[b].far == uses[a].far) ++b;
    for (std::size_t k = a + 1; k < b; ++k) {
      if (uses[k].key == uses[k - 1].key) uf.unite(uses[k - 1].node, uses[k].node);
    }
    std::uint32_t first_root = uf.find(uses[a].node);
    bool split = false;
    for (std::size_t k = a + 1; k < b && !split; ++k) split = uf.find(uses[k].node) != first_root;
    if (split) out.edges.push_back({v, uses[a].far});
    uf.clear();
    a = b;
  }
}

std::string list_examples(std::size_t count, std::size_t max_examples, auto&& name) {
  std::string s = " (";
  for (std::size_t i = 0; i < count && i < max_examples; ++i) s += (i ? ", " : "") + name(i);
  return s + (count > max_examples ? ", ...)" : ")");
}

}  // namespace

std::uint32_t SeamReport::max_fans() const {
  return vertex_fans.empty() ? 0 : *std::max_element(vertex_fans.begin(), vertex_fans.end());
}

SeamReport find_seams(const HexMesh& mesh) {
  const StarPieces s = star_pieces(mesh);
  SeamReport out;
  std::vector<EdgeFaceUse> uses;
  TouchedUnionFind uf;
  for (std::uint32_t v = 0; v < s.corners.size(); ++v) {
    if (s.piece_count[v] >= 2) {
      out.vertices.push_back(v);
      out.vertex_fans.push_back(s.piece_count[v]);
    }
    seam_edges_at(mesh, v, s.corners[v], uses, uf, out);
  }
  return out;
}

std::string describe_seams(const SeamReport& seams, std::size_t max_examples) {
  std::string s;
  if (!seams.edges.empty()) {
    const std::size_t n = seams.edges.size();
    s += std::to_string(n) + (n == 1 ? " edge" : " edges") + " where hexes meet only along the edge" +
         list_examples(n, max_examples, [&](std::size_t i) {
           return std::to_string(seams.edges[i][0]) + "-" + std::to_string(seams.edges[i][1]);
         });
  }
  if (!seams.vertices.empty()) {
    const std::size_t n = seams.vertices.size();
    const std::uint32_t lo = *std::min_element(seams.vertex_fans.begin(), seams.vertex_fans.end());
    const std::uint32_t hi = seams.max_fans();
    if (!s.empty()) s += "; ";
    s += std::to_string(n) + (n == 1 ? " vertex whose hexes form " : " vertices whose hexes form ") +
         std::to_string(lo) + (lo == hi ? "" : " to " + std::to_string(hi)) + " separate fans" +
         list_examples(n, max_examples, [&](std::size_t i) { return std::to_string(seams.vertices[i]); });
  }
  if (!seams.vertices.empty()) s += "; re-run with --unglue to split them";
  return s;
}

}  // namespace hexproof
