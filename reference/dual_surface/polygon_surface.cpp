#include "reference/dual_surface/polygon_surface.h"

#include <algorithm>
#include <tuple>

#include "reference/common/union_find.h"

using namespace hexproof::detail;

namespace hexproof {

PolygonSurface PolygonSurface::build(std::vector<double> points, Csr<std::uint32_t> faces,
                                     const std::vector<std::uint32_t>& side_keys) {
  PolygonSurface s;
  s.points_ = std::move(points);
  s.faces_ = std::move(faces);
  s.number_edges(side_keys);
  s.count_pieces_and_loops();
  s.orient();
  return s;
}

void PolygonSurface::number_edges(const std::vector<std::uint32_t>& side_keys) {
  const std::size_t nv = vertex_count(), nf = faces_.size(), nu = faces_.total();
  // Edges numbered by sorted vertex pair: (hi, key, face, side) records bucketed by their smaller
  // vertex, then each bucket (a few uses) sorted, which is the order of one sort of
  // (lo, hi, key, face, side) without sorting everything.
  struct Use {
    std::uint32_t hi, key, face, side;
  };
  std::vector<std::uint32_t> start(nv + 1, 0);
  auto each_side = [&](auto visit) {
    for (std::uint32_t f = 0; f < nf; ++f) {
      const auto fv = faces_[f];
      for (std::uint32_t k = 0; k < fv.size(); ++k) {
        const std::uint32_t a = fv[k], b = fv[(k + 1) % fv.size()];
        visit(std::min(a, b), std::max(a, b), f, k);
      }
    }
  };
  each_side([&](std::uint32_t lo, std::uint32_t, std::uint32_t, std::uint32_t) { ++start[lo + 1]; });
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<Use> uses(nu);
  {
    std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
    each_side([&](std::uint32_t lo, std::uint32_t hi, std::uint32_t f, std::uint32_t k) {
      const std::uint32_t key = side_keys.empty() ? 0 : side_keys[faces_.offsets[f] + k];
      uses[cursor[lo]++] = {hi, key, f, k};
    });
  }
  auto before = [](const Use& x, const Use& y) {
    return std::tie(x.hi, x.key, x.face, x.side) < std::tie(y.hi, y.key, y.face, y.side);
  };
  // Uses of one edge are consecutive in the sorted buckets; a new edge starts where (lo, hi, key) changes.
  std::size_t ne = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    std::sort(uses.begin() + start[v], uses.begin() + start[v + 1], before);
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      ne += i == start[v] || uses[i].hi != uses[i - 1].hi || uses[i].key != uses[i - 1].key;
    }
  }
  edges_.reserve(ne);
  face_edges_.offsets = faces_.offsets;
  face_edges_.items.assign(nu, 0);
  // Uses are sorted by edge, then face: the faces of every edge come out increasing.
  edge_faces_.offsets.assign(1, 0);
  edge_faces_.offsets.reserve(ne + 1);
  edge_faces_.items.resize(nu);
  for (std::uint32_t v = 0; v < nv; ++v) {
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const Use& u = uses[i];
      if (i == start[v] || u.hi != uses[i - 1].hi || u.key != uses[i - 1].key) {
        if (!edges_.empty()) edge_faces_.offsets.push_back(i);
        edges_.push_back({SurfaceVertexId(v), SurfaceVertexId(u.hi)});
      }
      face_edges_.items[faces_.offsets[u.face] + u.side] = static_cast<std::uint32_t>(edges_.size() - 1);
      edge_faces_.items[i] = u.face;
    }
  }
  if (!edges_.empty()) edge_faces_.offsets.push_back(static_cast<std::uint32_t>(nu));
  vertex_faces_ = Csr<std::uint32_t>::build(nv, [&](auto emit) {
    for (std::uint32_t f = 0; f < nf; ++f) {
      const auto fv = faces_[f];
      for (std::uint32_t k = 0; k < fv.size(); ++k) {
        // A face visiting a vertex twice is listed twice: keeps valence honest.
        emit(fv[k], f);
      }
    }
  });
  vertex_edges_ = Csr<std::uint32_t>::build(nv, [&](auto emit) {
    for (std::uint32_t e = 0; e < ne; ++e) {
      emit(edges_[e][0].value, e);
      emit(edges_[e][1].value, e);
    }
  });
}

// Boundary and non-manifold edges, pieces (faces joined across edges) and boundary loops.
void PolygonSurface::count_pieces_and_loops() {
  const std::size_t nv = vertex_count(), nf = faces_.size(), ne = edges_.size();
  UnionFind pieces(nf), loops(nv);
  std::vector<std::uint8_t> on_boundary(nv, 0);
  for (std::uint32_t e = 0; e < ne; ++e) {
    const auto ef = edge_faces_[e];
    if (ef.size() == 1) {
      ++boundary_edges_;
      loops.unite(edges_[e][0].value, edges_[e][1].value);
      on_boundary[edges_[e][0].value] = on_boundary[edges_[e][1].value] = 1;
    }
    if (ef.size() > 2) ++non_manifold_edges_;
    for (std::size_t i = 1; i < ef.size(); ++i) pieces.unite(ef[0], ef[i]);
  }
  std::vector<std::uint32_t> ids;
  pieces_ = pieces.dense_ids(ids, [](std::uint32_t) { return true; });
  boundary_loops_ = loops.dense_ids(ids, [&](std::uint32_t v) { return on_boundary[v] != 0; });
}

// Orientation: breadth-first over manifold interior edges, a face gets a flip bit relative to
// its piece's first face; a conflict makes the surface non-orientable.
void PolygonSurface::orient() {
  const std::size_t nf = faces_.size();
  std::vector<std::uint8_t> flip(nf, 0), seen(nf, 0);
  auto walks_forward = [&](std::uint32_t f, std::uint32_t e) {
    // True when face f walks edge e from its smaller to its larger vertex (first use of e).
    const auto fv = faces_[f];
    const auto fe = face_edges_[f];
    for (std::uint32_t k = 0; k < fe.size(); ++k) {
      if (fe[k] == e) return fv[k] == edges_[e][0].value;
    }
    return true;
  };
  std::vector<std::uint32_t> queue;
  for (std::uint32_t start = 0; start < nf; ++start) {
    if (seen[start]) continue;
    seen[start] = 1;
    queue.assign(1, start);
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const std::uint32_t f = queue[qi];
      for (std::uint32_t e : face_edges_[f]) {
        const auto ef = edge_faces_[e];
        if (ef.size() != 2) continue;
        const std::uint32_t g = ef[0] == f ? ef[1] : ef[0];
        // Consistent orientations walk a shared edge in opposite directions.
        const bool same_dir = walks_forward(f, e) == walks_forward(g, e);
        const std::uint8_t want = static_cast<std::uint8_t>(flip[f] ^ (same_dir ? 1 : 0));
        if (g == f) {
          if (same_dir) orientable_ = false;
          continue;
        }
        if (!seen[g]) {
          seen[g] = 1;
          flip[g] = want;
          queue.push_back(g);
        } else if (flip[g] != want) {
          orientable_ = false;
        }
      }
    }
  }
}

}  // namespace hexproof
