#include "validators/simple_star.h"

#include <algorithm>
#include <bit>
#include <span>
#include <optional>
#include <utility>

#include "reference/mesh/reference_cell.h"

namespace hexproof::validators {

namespace {

// Index of `value` in `list`, appended when absent.
std::uint32_t index_of(std::vector<std::uint32_t>& list, std::uint32_t value) {
  for (std::uint32_t i = 0; i < list.size(); ++i) {
    if (list[i] == value) return i;
  }
  list.push_back(value);
  return static_cast<std::uint32_t>(list.size() - 1);
}

// v is a corner of every hex at v, and (no repeated vertices) only one: found without a branch
// per corner, as the corner differs from hex to hex.
int corner_of(std::span<const std::uint32_t, 8> hv, std::uint32_t v) {
  unsigned at = 0;
  for (int c = 0; c < 8; ++c) at |= unsigned{hv[c] == v} << c;
  return std::countr_zero(at);
}

}  // namespace

bool SimpleStar::has_doublet() {
  if (edges_.size() <= kLocalEdges) {
    // Local edge indices below 16: a pair is one bit of 256.
    std::array<std::uint64_t, kLocalEdges * kLocalEdges / 64> seen{};
    for (const auto& [a, b] : local_ends_) {
      const std::uint32_t bit = std::min(a, b) * kLocalEdges + std::max(a, b);
      const std::uint64_t mask = std::uint64_t{1} << (bit % 64);
      if (seen[bit / 64] & mask) return true;
      seen[bit / 64] |= mask;
    }
    return false;
  }
  std::sort(ends_.begin(), ends_.end());
  return std::adjacent_find(ends_.begin(), ends_.end()) != ends_.end();
}

SimpleStarAnswer SimpleStar::test(const HexMesh& mesh, const Topology& topo, VertexId v) {
  if (topo.is_manifold() && !topo.vertex_on_boundary(v)) return test_interior(mesh, topo, v);
  return test_general(mesh, topo, v);
}

SimpleStarAnswer SimpleStar::test_general(const HexMesh& mesh, const Topology& topo, VertexId v) {
  SimpleStarAnswer out;
  const auto hexes = topo.vertex_hexes(v);
  const CornerTables& tables = corner_tables();
  edges_.clear();
  ends_.clear();
  local_ends_.clear();
  uf_.reset(hexes.size());
  std::int64_t single_uses = 0, double_uses = 0;  // corner faces used by one hex, by two
  bool link_ok = true;
  for (std::uint32_t t = 0; t < hexes.size(); ++t) {
    const HexId h(hexes[t]);
    const int corner = corner_of(mesh.hex(h), v.value);
    std::array<std::uint32_t, 3> e{}, local{};
    for (int k = 0; k < 3; ++k) {
      e[k] = topo.hex_edge(h, tables.edges[corner][k]).value;
      local[k] = index_of(edges_, e[k]);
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
        const int k1 = (k + 1) % 3;
        ends_.push_back(std::uint64_t{std::min(e[k], e[k1])} << 32 | std::max(e[k], e[k1]));
        local_ends_.push_back({static_cast<std::uint8_t>(local[k]), static_cast<std::uint8_t>(local[k1])});
      }
    }
  }
  for (std::uint32_t e : edges_) {
    if (!topo.edge_fan_manifold(EdgeId(e))) link_ok = false;  // triangles at a link vertex: not one fan
  }
  if (link_ok && uf_.classes() == 1) {
    const std::int64_t faces = single_uses + double_uses / 2;
    const auto chi = static_cast<std::int64_t>(edges_.size()) - faces + static_cast<std::int64_t>(hexes.size());
    out.link_ok = chi == (single_uses > 0 ? 1 : 2);
  }
  out.has_doublet = has_doublet();
  return out;
}

SimpleStarAnswer SimpleStar::test_interior(const HexMesh& mesh, const Topology& topo, VertexId v) {
  if (const std::optional<SimpleStarAnswer> small = test_small_interior(mesh, topo, v)) return *small;
  return test_interior_any_size(mesh, topo, v);
}

SimpleStarAnswer SimpleStar::test_interior_any_size(const HexMesh& mesh, const Topology& topo, VertexId v) {
  const auto hexes = topo.vertex_hexes(v);
  edges_.clear();
  corners_.resize(hexes.size());
  for (std::size_t t = 0; t < hexes.size(); ++t) {
    const auto hv = mesh.hex(HexId(hexes[t]));
    const auto& n = cell::kCornerNeighbours[corner_of(hv, v.value)];
    corners_[t] = {index_of(edges_, hv[n[0]]), index_of(edges_, hv[n[1]]), index_of(edges_, hv[n[2]])};
  }
  SimpleStarAnswer out;
  // Euler characteristic V - 3F/2 + F of a sphere: 2V - F = 4.
  out.link_ok = 2 * edges_.size() == hexes.size() + 4 && connected_link();
  // Each face at v gives its neighbour pair at its two hexes: fewer distinct pairs than the
  // 3F/2 faces means two faces share a pair.
  out.has_doublet = distinct_face_pairs() < 3 * hexes.size() / 2;
  return out;
}

// The same answers in one pass over the hexes, for links of at most kLocalEdges link vertices:
// the link's edges as a 16 x 16 bit matrix, whose repeated entries count the repeated pairs and
// whose closure from one link vertex tells whether the link is connected (triangles that share a
// link vertex are joined by their edges through it).
std::optional<SimpleStarAnswer> SimpleStar::test_small_interior(const HexMesh& mesh, const Topology& topo, VertexId v) {
  const auto hexes = topo.vertex_hexes(v);
  std::array<std::uint32_t, kLocalEdges> neighbours;
  std::uint32_t count = 0;
  auto local = [&](std::uint32_t w) -> std::uint32_t {
    for (std::uint32_t i = 0; i < count; ++i) {
      if (neighbours[i] == w) return i;
    }
    if (count == kLocalEdges) return kLocalEdges;  // too many: the general path
    neighbours[count] = w;
    return count++;
  };
  std::array<std::uint16_t, kLocalEdges> adjacent{};
  std::size_t repeated = 0;  // pair insertions that found the pair already there
  auto insert = [&](std::uint32_t a, std::uint32_t b) {
    repeated += (adjacent[a] >> b) & 1u;
    adjacent[a] |= static_cast<std::uint16_t>(1u << b);
    adjacent[b] |= static_cast<std::uint16_t>(1u << a);
  };
  for (const std::uint32_t h : hexes) {
    const auto hv = mesh.hex(HexId(h));
    const auto& n = cell::kCornerNeighbours[corner_of(hv, v.value)];
    const std::uint32_t a = local(hv[n[0]]), b = local(hv[n[1]]), c = local(hv[n[2]]);
    if (a == kLocalEdges || b == kLocalEdges || c == kLocalEdges) return std::nullopt;
    insert(a, b);
    insert(b, c);
    insert(c, a);
  }
  std::uint32_t reached = 1, grown = 0;
  while (grown != reached) {
    grown = reached;
    for (std::uint32_t i = 0; i < count; ++i) {
      if ((grown >> i) & 1u) reached |= adjacent[i];
    }
  }
  SimpleStarAnswer out;
  const std::size_t insertions = 3 * hexes.size();  // pair insertions, two per face at v
  out.link_ok = 2 * count == hexes.size() + 4 && reached == (1u << count) - 1;
  out.has_doublet = insertions - repeated < insertions / 2;
  return out;
}

bool SimpleStar::connected_link() {
  const std::size_t n = edges_.size();
  if (n <= 64) {
    // The pieces met so far, as disjoint bit sets of link vertices: a triangle merges every
    // piece it touches into one.
    pieces_.clear();
    for (const auto& t : corners_) {
      std::uint64_t merged = std::uint64_t{1} << t[0] | std::uint64_t{1} << t[1] | std::uint64_t{1} << t[2];
      std::size_t kept = 0;
      for (const std::uint64_t p : pieces_) {
        if ((p & merged) != 0) {
          merged |= p;
        } else {
          pieces_[kept++] = p;
        }
      }
      pieces_.resize(kept);
      pieces_.push_back(merged);
    }
    return pieces_.size() == 1;
  }
  uf_.reset(n);
  for (const auto& t : corners_) {
    uf_.unite(t[0], t[1]);
    uf_.unite(t[0], t[2]);
  }
  return uf_.classes() == 1;
}

std::size_t SimpleStar::distinct_face_pairs() {
  auto ordered = [](std::uint32_t a, std::uint32_t b) { return std::pair{std::min(a, b), std::max(a, b)}; };
  if (edges_.size() <= kLocalEdges) {
    // A pair of local indices below 16 is one bit of 256.
    std::array<std::uint64_t, kLocalEdges * kLocalEdges / 64> seen{};
    for (const auto& t : corners_) {
      for (int k = 0; k < 3; ++k) {
        const auto [a, b] = ordered(t[k], t[(k + 1) % 3]);
        const std::uint32_t bit = a * kLocalEdges + b;
        seen[bit / 64] |= std::uint64_t{1} << (bit % 64);
      }
    }
    std::size_t count = 0;
    for (const std::uint64_t w : seen) count += static_cast<std::size_t>(std::popcount(w));
    return count;
  }
  ends_.clear();
  for (const auto& t : corners_) {
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = ordered(t[k], t[(k + 1) % 3]);
      ends_.push_back(std::uint64_t{a} << 32 | b);
    }
  }
  std::sort(ends_.begin(), ends_.end());
  return static_cast<std::size_t>(std::unique(ends_.begin(), ends_.end()) - ends_.begin());
}

}  // namespace hexproof::validators
