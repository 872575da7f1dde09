#include "validators/simple_star.h"

#include <algorithm>

namespace hexproof::validators {

SimpleStarAnswer SimpleStar::test(const HexMesh& mesh, const Topology& topo, VertexId v) {
  SimpleStarAnswer out;
  const auto hexes = topo.vertex_hexes(v);
  const CornerTables& tables = corner_tables();
  edges_.clear();
  ends_.clear();
  uf_.reset(hexes.size());
  std::int64_t single_uses = 0, double_uses = 0;  // corner faces used by one hex, by two
  bool link_ok = true;
  for (std::uint32_t t = 0; t < hexes.size(); ++t) {
    const HexId h(hexes[t]);
    const auto hv = mesh.hex(h);
    const int corner = static_cast<int>(std::find(hv.begin(), hv.end(), v.value) - hv.begin());
    std::array<std::uint32_t, 3> e{};
    for (int k = 0; k < 3; ++k) {
      e[k] = topo.hex_edge(h, tables.edges[corner][k]).value;
      if (std::find(edges_.begin(), edges_.end(), e[k]) == edges_.end()) edges_.push_back(e[k]);
    }
    for (int k = 0; k < 3; ++k) {
      const auto halffaces = topo.face_halffaces(topo.hex_face(h, tables.faces[corner][k]));
      if (halffaces.size() > 2) link_ok = false;  // a link edge in three triangles
      if (halffaces.size() == 1) ++single_uses;
      if (halffaces.size() == 2) {
        ++double_uses;
        // Glue the two triangles once, from the smaller hex.
        const HexId other = halffaces[0].hex() == h ? halffaces[1].hex() : halffaces[0].hex();
        if (other.value > h.value) {
          const auto at = std::lower_bound(hexes.begin() + t, hexes.end(), other.value);
          uf_.unite(t, static_cast<std::uint32_t>(at - hexes.begin()));
        }
      }
      // Each face once, at its first half-face's hex.
      if (halffaces[0].hex() == h) {
        const std::uint32_t a = e[k], b = e[(k + 1) % 3];
        ends_.push_back(std::uint64_t{std::min(a, b)} << 32 | std::max(a, b));
      }
    }
  }
  for (std::uint32_t e : edges_) {
    if (!topo.edge_fan_manifold(EdgeId(e))) link_ok = false;  // triangles at a link vertex: not one fan
  }
  if (link_ok && uf_.components() == 1) {
    const std::int64_t faces = single_uses + double_uses / 2;
    const auto chi = static_cast<std::int64_t>(edges_.size()) - faces + static_cast<std::int64_t>(hexes.size());
    out.link_ok = chi == (single_uses > 0 ? 1 : 2);
  }
  // Pair by pair on a small star, sorted on a large one.
  constexpr std::size_t kPairwise = 32;
  if (ends_.size() <= kPairwise) {
    for (std::size_t i = 0; i < ends_.size() && !out.has_doublet; ++i) {
      for (std::size_t j = i + 1; j < ends_.size(); ++j) out.has_doublet |= ends_[i] == ends_[j];
    }
  } else {
    std::sort(ends_.begin(), ends_.end());
    out.has_doublet = std::adjacent_find(ends_.begin(), ends_.end()) != ends_.end();
  }
  return out;
}

}  // namespace hexproof::validators
