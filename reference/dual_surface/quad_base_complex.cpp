#include "reference/dual_surface/quad_base_complex.h"

#include <algorithm>

#include "reference/common/union_find.h"

namespace hexproof {
namespace {
using u32 = std::uint32_t;

// Position of edge e among the sides of face f (first use), or kNone.
u32 side_of(const PolygonSurface& s, u32 f, u32 e) {
  const auto fe = s.face_edges(f);
  for (u32 k = 0; k < fe.size(); ++k) {
    if (fe[k] == e) return k;
  }
  return QuadBaseComplex::kNone;
}

}  // namespace

QuadBaseComplex QuadBaseComplex::build(const PolygonSurface& s) {
  QuadBaseComplex q;
  const std::size_t nv = s.vertex_count(), ne = s.edge_count(), nf = s.face_count();
  auto is_quad = [&](u32 f) { return s.face_vertices(f).size() == 4; };

  // Singular vertices.
  q.singular_.assign(nv, 0);
  for (u32 v = 0; v < nv; ++v) {
    std::size_t boundary = 0;
    bool odd = false;
    for (u32 e : s.vertex_edges(VertexId(v))) {
      boundary += s.edge_on_boundary(EdgeId(e));
      odd |= s.edge_non_manifold(EdgeId(e));
    }
    for (u32 f : s.vertex_faces(VertexId(v))) odd |= !is_quad(f);
    const std::size_t valence = s.vertex_faces(VertexId(v)).size();
    // A manifold star: as many edges as faces inside, one more on the boundary.
    const std::size_t star_edges = s.vertex_edges(VertexId(v)).size();
    if (boundary == 0) {
      odd |= valence != 4 || star_edges != valence;
    } else {
      odd |= boundary != 2 || valence != 2 || star_edges != valence + 1;
    }
    q.singular_[v] = odd ? 1 : 0;
    q.singular_count_ += odd;
  }

  // Complex edges: boundary, non-manifold, sides of non-quads, separatrices.
  std::vector<std::uint8_t> in_complex(ne, 0);
  for (u32 e = 0; e < ne; ++e) in_complex[e] = s.edge_faces(EdgeId(e)).size() != 2;
  for (u32 f = 0; f < nf; ++f) {
    if (!is_quad(f)) {
      for (u32 e : s.face_edges(f)) in_complex[e] = 1;
    }
  }
  // The edge leaving regular interior vertex v straight on from edge `from`.
  auto straight_on = [&](u32 v, u32 from) {
    const auto around = s.vertex_edges(VertexId(v));
    for (u32 e : around) {
      if (e == from) continue;
      bool shares_face = false;
      for (u32 f : s.edge_faces(EdgeId(e))) {
        const auto fe = s.face_edges(f);
        shares_face |= std::find(fe.begin(), fe.end(), from) != fe.end();
      }
      if (!shares_face) return e;
    }
    return kNone;
  };
  for (u32 v = 0; v < nv; ++v) {
    if (!q.singular_[v]) continue;
    for (u32 first : s.vertex_edges(VertexId(v))) {
      if (s.edge_faces(EdgeId(first)).size() != 2) continue;
      u32 e = first, at = v;
      while (e != kNone && !in_complex[e]) {
        in_complex[e] = 1;
        const auto ends = s.edge_vertices(EdgeId(e));
        at = ends[0].value == at ? ends[1].value : ends[0].value;
        if (q.singular_[at]) break;
        bool boundary = false;
        for (u32 x : s.vertex_edges(VertexId(at))) boundary |= s.edge_on_boundary(EdgeId(x));
        if (boundary) break;
        e = straight_on(at, e);
      }
    }
  }

  // Corners.
  q.corner_.assign(nv, 0);
  for (u32 v = 0; v < nv; ++v) {
    u32 count = 0, a = kNone, b = kNone;
    for (u32 e : s.vertex_edges(VertexId(v))) {
      if (!in_complex[e]) continue;
      (count == 0 ? a : b) = e;
      ++count;
    }
    bool corner = q.singular_[v] || (count != 0 && count != 2);
    if (!corner && count == 2) {
      for (u32 f : s.edge_faces(EdgeId(a))) {
        const auto fe = s.face_edges(f);
        corner |= std::find(fe.begin(), fe.end(), b) != fe.end();
      }
    }
    q.corner_[v] = corner ? 1 : 0;
    q.corner_count_ += corner;
  }

  // Links.
  std::vector<EdgeId> members;
  for (u32 e = 0; e < ne; ++e) {
    if (in_complex[e]) members.push_back(EdgeId(e));
  }
  q.chains_ = trace_chains(
      nv, ne, [&](EdgeId e) { return s.edge_vertices(e); }, members, q.corner_);

  // Components and directions: faces and (quad, axis) slots joined across non-complex edges.
  UnionFind faces(nf), slots(2 * nf);
  for (u32 e = 0; e < ne; ++e) {
    if (in_complex[e]) continue;
    const auto ef = s.edge_faces(EdgeId(e));
    const u32 f = ef[0], g = ef[1];
    faces.unite(f, g);
    const u32 i = side_of(s, f, e) % 2, j = side_of(s, g, e) % 2;
    slots.unite(2 * f + i, 2 * g + j);
    slots.unite(2 * f + (1 - i), 2 * g + (1 - j));
  }
  const u32 nc = faces.dense_ids(q.component_of_face_, [](u32) { return true; });
  q.component_faces_ = Csr<u32>::build(nc, [&](auto emit) {
    for (u32 f = 0; f < nf; ++f) emit(q.component_of_face_[f], f);
  });
  std::vector<u32> direction_of_slot(2 * nf, kNone), local_of_root(2 * nf, kNone);
  q.directions_.assign(nc, 0);
  for (u32 c = 0; c < nc; ++c) {
    u32 next = 0;
    for (u32 f : q.component_faces_[c]) {
      if (!is_quad(f)) continue;
      for (u32 a = 0; a < 2; ++a) {
        const u32 r = slots.find(2 * f + a);
        if (local_of_root[r] == kNone) local_of_root[r] = next++;
        direction_of_slot[2 * f + a] = local_of_root[r];
      }
    }
    q.directions_[c] = next;
  }

  // Links per component and per (component, direction); sides of each link.
  const auto& link_of_edge = q.chains_.chain_of_edge;
  std::vector<std::pair<u32, u32>> scratch;  // (direction or 3 for "side only", link)
  for (u32 c = 0; c < nc; ++c) {
    scratch.clear();
    for (u32 f : q.component_faces_[c]) {
      const auto fe = s.face_edges(f);
      for (u32 k = 0; k < fe.size(); ++k) {
        const u32 l = link_of_edge[fe[k]];
        if (l == EdgeChains::kNone) continue;
        scratch.emplace_back(3, l);
        if (is_quad(f)) scratch.emplace_back(direction_of_slot[2 * f + k % 2], l);
      }
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    for (u32 d = 0; d < 4; ++d) {
      for (const auto& [dir, l] : scratch) {
        if (dir != d) continue;
        if (d == 3) {
          q.component_links_.push_row_item(l);
        } else {
          q.direction_links_.push_row_item(l);
        }
      }
      if (d == 3) {
        q.component_links_.close_row();
      } else {
        q.direction_links_.close_row();
      }
    }
  }
  const std::size_t nl = q.chains_.chains.size();
  q.link_sides_.assign(nl, {CellComplexView::kOutside, CellComplexView::kOutside});
  for (u32 l = 0; l < nl; ++l) {
    const auto ef = s.edge_faces(q.chains_.edges[l][0]);
    q.non_manifold_links_ += ef.size() > 2;
    std::array<u32, 2> sides = {q.component_of_face_[ef[0]],
                                ef.size() > 1 ? q.component_of_face_[ef[1]] : CellComplexView::kOutside};
    if (sides[1] < sides[0]) std::swap(sides[0], sides[1]);
    q.link_sides_[l] = sides;
  }
  return q;
}

CellComplexView QuadBaseComplex::cell_view() const {
  CellComplexView v;
  v.cell_count = component_faces_.size();
  v.element_count = chains_.chains.size();
  v.side_count = chains_.chains.size();
  v.direction_elements = &direction_links_;
  v.cell_sides = &component_links_;
  v.side_elements = nullptr;
  v.side_cells = link_sides_;
  return v;
}

}  // namespace hexproof
