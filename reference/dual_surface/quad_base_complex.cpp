#include "reference/dual_surface/quad_base_complex.h"

#include <algorithm>
#include <array>

#include "reference/common/union_find.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {
using u32 = std::uint32_t;

// Position of edge e among the sides of face f (first use), or kNone.
u32 side_of(const PolygonSurface& s, u32 f, u32 e) {
  const auto fe = s.face_edges(f);
  for (u32 k = 0; k < fe.size(); ++k) {
    if (fe[k] == e) return k;
  }
  return kNone;
}

bool is_quad(const PolygonSurface& s, u32 f) { return s.face_vertices(f).size() == 4; }

// The edge leaving regular interior vertex v straight on from edge `from`: the one sharing no
// face with it.
u32 straight_on(const PolygonSurface& s, u32 v, u32 from) {
  for (u32 e : s.vertex_edges(SurfaceVertexId(v))) {
    if (e == from) continue;
    bool shares_face = false;
    for (u32 f : s.edge_faces(SurfaceEdgeId(e))) {
      const auto fe = s.face_edges(f);
      shares_face |= std::find(fe.begin(), fe.end(), from) != fe.end();
    }
    if (!shares_face) return e;
  }
  return kNone;
}

bool touches_boundary(const PolygonSurface& s, u32 v) {
  for (u32 x : s.vertex_edges(SurfaceVertexId(v))) {
    if (s.edge_on_boundary(SurfaceEdgeId(x))) return true;
  }
  return false;
}

}  // namespace

QuadBaseComplex QuadBaseComplex::build(const PolygonSurface& s) {
  QuadBaseComplex q;
  q.mark_singular_vertices(s);
  const std::vector<std::uint8_t> in_complex = q.complex_edges(s);
  q.mark_corners(s, in_complex);
  std::vector<SurfaceEdgeId> members;
  members.reserve(static_cast<std::size_t>(std::count(in_complex.begin(), in_complex.end(), 1)));
  for (SurfaceEdgeId e : s.edges()) {
    if (in_complex[e.value]) members.push_back(e);
  }
  q.chains_ = trace_chains<SurfaceEdgeId>(
      s.vertex_count(), s.edge_count(), [&](SurfaceEdgeId e) { return s.edge_vertices(e); }, members, q.corner_);
  const std::vector<u32> direction_of_slot = q.components_and_directions(s, in_complex);
  q.component_link_rows(s, direction_of_slot);
  q.link_sides(s);
  return q;
}

void QuadBaseComplex::mark_singular_vertices(const PolygonSurface& s) {
  const std::size_t nv = s.vertex_count();
  singular_.assign(nv, 0);
  for (SurfaceVertexId v : s.vertices()) {
    std::size_t boundary = 0;
    bool odd = false;
    for (u32 e : s.vertex_edges(v)) {
      boundary += s.edge_on_boundary(SurfaceEdgeId(e));
      odd |= s.edge_non_manifold(SurfaceEdgeId(e));
    }
    for (u32 f : s.vertex_faces(v)) odd |= !is_quad(s, f);
    const std::size_t valence = s.vertex_faces(v).size();
    // A manifold star: as many edges as faces inside, one more on the boundary.
    const std::size_t star_edges = s.vertex_edges(v).size();
    if (boundary == 0) {
      odd |= valence != 4 || star_edges != valence;
    } else {
      odd |= boundary != 2 || valence != 2 || star_edges != valence + 1;
    }
    singular_[v.value] = odd ? 1 : 0;
    singular_count_ += odd;
  }
}

// Per edge, whether it is a complex edge: boundary, non-manifold, a side of a non-quad, or on a
// separatrix.
std::vector<std::uint8_t> QuadBaseComplex::complex_edges(const PolygonSurface& s) const {
  const std::size_t ne = s.edge_count(), nf = s.face_count();
  std::vector<std::uint8_t> in_complex(ne, 0);
  for (SurfaceEdgeId e : s.edges()) in_complex[e.value] = s.edge_faces(e).size() != 2;
  for (u32 f = 0; f < nf; ++f) {
    if (!is_quad(s, f)) {
      for (u32 e : s.face_edges(f)) in_complex[e] = 1;
    }
  }
  for (SurfaceVertexId v : s.vertices()) {
    if (!singular_[v.value]) continue;
    for (u32 first : s.vertex_edges(v)) {
      if (s.edge_faces(SurfaceEdgeId(first)).size() != 2) continue;
      u32 e = first, at = v.value;
      while (e != kNone && !in_complex[e]) {
        in_complex[e] = 1;
        const auto ends = s.edge_vertices(SurfaceEdgeId(e));
        at = ends[0].value == at ? ends[1].value : ends[0].value;
        if (singular_[at] || touches_boundary(s, at)) break;
        e = straight_on(s, at, e);
      }
    }
  }
  return in_complex;
}

void QuadBaseComplex::mark_corners(const PolygonSurface& s, const std::vector<std::uint8_t>& in_complex) {
  const std::size_t nv = s.vertex_count();
  corner_.assign(nv, 0);
  for (SurfaceVertexId v : s.vertices()) {
    u32 count = 0, a = kNone, b = kNone;
    for (u32 e : s.vertex_edges(v)) {
      if (!in_complex[e]) continue;
      (count == 0 ? a : b) = e;
      ++count;
    }
    bool corner = singular_[v.value] || (count != 0 && count != 2);
    if (!corner && count == 2) {
      for (u32 f : s.edge_faces(SurfaceEdgeId(a))) {
        const auto fe = s.face_edges(f);
        corner |= std::find(fe.begin(), fe.end(), b) != fe.end();
      }
    }
    corner_[v.value] = corner ? 1 : 0;
    corner_count_ += corner;
  }
}

// Components and directions: faces and (quad, axis) slots joined across non-complex edges.
// Returns the component-local direction of every slot (kNone on non-quads).
std::vector<u32> QuadBaseComplex::components_and_directions(const PolygonSurface& s,
                                                            const std::vector<std::uint8_t>& in_complex) {
  const std::size_t nf = s.face_count();
  UnionFind faces(nf), slots(2 * nf);
  for (SurfaceEdgeId e : s.edges()) {
    if (in_complex[e.value]) continue;
    const auto ef = s.edge_faces(e);
    const u32 f = ef[0], g = ef[1];
    faces.unite(f, g);
    const u32 i = side_of(s, f, e.value) % 2, j = side_of(s, g, e.value) % 2;
    slots.unite(2 * f + i, 2 * g + j);
    slots.unite(2 * f + (1 - i), 2 * g + (1 - j));
  }
  const u32 nc = faces.dense_ids(component_of_face_, [](u32) { return true; });
  component_faces_ = Csr<u32>::build(nc, [&](auto emit) {
    for (u32 f = 0; f < nf; ++f) emit(component_of_face_[f], f);
  });
  std::vector<u32> direction_of_slot(2 * nf, kNone), local_of_root(2 * nf, kNone);
  directions_.assign(nc, 0);
  for (u32 c = 0; c < nc; ++c) {
    u32 next = 0;
    for (u32 f : component_faces_[c]) {
      if (!is_quad(s, f)) continue;
      for (u32 a = 0; a < 2; ++a) {
        const u32 r = slots.find(2 * f + a);
        if (local_of_root[r] == kNone) local_of_root[r] = next++;
        direction_of_slot[2 * f + a] = local_of_root[r];
      }
    }
    directions_[c] = next;
  }
  return direction_of_slot;
}

// Links per component (component_links_) and per (component, direction) (direction_links_).
void QuadBaseComplex::component_link_rows(const PolygonSurface& s, const std::vector<u32>& direction_of_slot) {
  const auto& link_of_edge = chains_.chain_of_edge;
  const std::size_t nc = component_faces_.size(), nl = chains_.chains.size();
  // Row 3 is "side only" (component_links_). A link met again by the same component and row is
  // skipped by its stamp, so a row is only its distinct links, sorted (a few per component).
  std::vector<u32> stamp(4 * nl, kNone);
  std::array<std::vector<u32>, 4> rows;
  auto add = [&](u32 c, u32 row, u32 l) {
    if (stamp[4 * l + row] == c) return;
    stamp[4 * l + row] = c;
    rows[row].push_back(l);
  };
  // Sized for a manifold surface, where a link bounds at most two components.
  component_links_.offsets.reserve(nc + 1);
  component_links_.items.reserve(2 * nl);
  direction_links_.offsets.reserve(3 * nc + 1);
  direction_links_.items.reserve(2 * nl);
  for (u32 c = 0; c < nc; ++c) {
    for (auto& row : rows) row.clear();
    for (u32 f : component_faces_[c]) {
      const auto fe = s.face_edges(f);
      for (u32 k = 0; k < fe.size(); ++k) {
        const u32 l = link_of_edge[fe[k]];
        if (l == kNone) continue;
        add(c, 3, l);
        // A fourth direction or more (never on a block) has no row, as a direction of 3 is the side row.
        if (is_quad(s, f) && direction_of_slot[2 * f + k % 2] < 3) add(c, direction_of_slot[2 * f + k % 2], l);
      }
    }
    for (u32 d = 0; d < 4; ++d) {
      Csr<u32>& out = d == 3 ? component_links_ : direction_links_;
      std::sort(rows[d].begin(), rows[d].end());
      out.items.insert(out.items.end(), rows[d].begin(), rows[d].end());
      out.close_row();
    }
  }
}

void QuadBaseComplex::link_sides(const PolygonSurface& s) {
  const std::size_t nl = chains_.chains.size();
  link_sides_.assign(nl, {CellComplexView::kOutside, CellComplexView::kOutside});
  for (u32 l = 0; l < nl; ++l) {
    const auto ef = s.edge_faces(chains_.edges[l][0]);
    non_manifold_links_ += ef.size() > 2;
    std::array<u32, 2> sides = {component_of_face_[ef[0]],
                                ef.size() > 1 ? component_of_face_[ef[1]] : CellComplexView::kOutside};
    if (sides[1] < sides[0]) std::swap(sides[0], sides[1]);
    link_sides_[l] = sides;
  }
}

CellComplexView QuadBaseComplex::cell_view() const {
  // The sides are the links themselves: no side_elements.
  return {component_faces_.size(), chains_.chains.size(), chains_.chains.size(), direction_links_, component_links_,
          std::nullopt, link_sides_};
}

}  // namespace hexproof
