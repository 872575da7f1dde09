#include "reference/constraints/features.h"
#include "reference/common/vec3.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reference/mesh/errors.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {
using namespace vec3;  // NOLINT: the small vector helpers read better unqualified
}  // namespace

std::array<FaceId, 2> boundary_faces_of_edge(const Topology& topo, EdgeId e) {
  const auto fan = topo.edge_fan(e);
  return {topo.fan_face_before(fan.front()), topo.fan_face_after(fan.back())};
}

std::array<double, 3> boundary_face_normal(const HexMesh& mesh, const Topology& topo, FaceId f) {
  const auto v = topo.face_vertices(f);
  const Vec n = cross(sub(mesh.point(v[2]), mesh.point(v[0])), sub(mesh.point(v[3]), mesh.point(v[1])));
  const double l = norm(n);
  if (!(l > 0) || !std::isfinite(l)) return {0, 0, 0};
  return {n[0] / l, n[1] / l, n[2] / l};
}

double boundary_edge_turn_deg(const HexMesh& mesh, const Topology& topo, EdgeId e) {
  const auto faces = boundary_faces_of_edge(topo, e);
  return angle_deg(boundary_face_normal(mesh, topo, faces[0]), boundary_face_normal(mesh, topo, faces[1]));
}

double boundary_edge_interior_deg(const HexMesh& mesh, const Topology& topo, EdgeId e) {
  const auto faces = boundary_faces_of_edge(topo, e);
  const Vec na = boundary_face_normal(mesh, topo, faces[0]);
  const double turn = angle_deg(na, boundary_face_normal(mesh, topo, faces[1]));
  if (turn < 0) return -1;
  // Convex when the far side of the second face lies behind the first face's plane.
  const auto ends = topo.edge_vertices(e);
  const Point3 p = mesh.point(ends[0]);
  Vec far{0, 0, 0};
  for (VertexId v : topo.face_vertices(faces[1])) {
    const Vec d = sub(mesh.point(v), p);
    for (int k = 0; k < 3; ++k) far[k] += d[k] / 4;
  }
  return dot(na, far) <= 0 ? 180.0 - turn : 180.0 + turn;
}

namespace {

// Feature edges and corners from the reader's tags; tags off the boundary are counted, not used.
void mark_tagged_features(const Topology& topo, const FeatureTags& tags, BoundaryFeatures& out,
                          std::vector<std::uint8_t>& tagged_corner) {
  out.tags_dropped_by_reader = tags.dropped;
  for (const auto& t : tags.edges) {
    const bool in_range = t[0] < topo.vertex_count() && t[1] < topo.vertex_count();
    const EdgeId e = in_range ? topo.edge_between(VertexId(t[0]), VertexId(t[1])) : EdgeId::invalid();
    if (!e.valid() || !topo.edge_on_boundary(e)) {
      ++out.tag_edges_not_on_boundary;
      continue;
    }
    out.is_feature_edge[e.value] = 1;
  }
  for (std::uint32_t v : tags.corners) {
    if (v >= topo.vertex_count() || !topo.vertex_on_boundary(VertexId(v))) {
      ++out.tag_corners_not_on_boundary;
      continue;
    }
    tagged_corner[v] = 1;
  }
}

// Feature edges from the geometry: boundary edges whose two faces turn by more than the angle.
// In parallel: each edge writes its own byte.
void mark_sharp_edges(const HexMesh& mesh, const Topology& topo, double angle_deg, BoundaryFeatures& out) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, topo.edge_count()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const EdgeId e(static_cast<std::uint32_t>(i));
      if (topo.edge_on_boundary(e) && boundary_edge_turn_deg(mesh, topo, e) > angle_deg) out.is_feature_edge[i] = 1;
    }
  });
}

// The boundary faces in increasing id: blocks of faces in parallel, joined in block order.
std::vector<FaceId> find_boundary_faces(const Topology& topo) {
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  const std::size_t nf = topo.face_count();
  std::vector<std::vector<FaceId>> per_block((nf + kBlock - 1) / kBlock);
  tbb::parallel_for(std::size_t{0}, per_block.size(), [&](std::size_t b) {
    for (std::size_t f = b * kBlock; f < std::min(nf, (b + 1) * kBlock); ++f) {
      if (topo.face_on_boundary(FaceId(static_cast<std::uint32_t>(f)))) per_block[b].push_back(FaceId(static_cast<std::uint32_t>(f)));
    }
  });
  std::vector<FaceId> out;
  out.reserve(topo.boundary_face_count());
  for (const auto& block : per_block) out.insert(out.end(), block.begin(), block.end());
  return out;
}

// Surfaces: boundary faces joined across non-feature boundary edges, flooded from the smallest
// unvisited face so that surfaces are numbered by their smallest face. The flood numbers the
// boundary faces by their index in out.boundary_faces (a binary search), and surface_of_face is
// sparse: a dense array over every face would be 12 bytes per hex on a grid.
void flood_surfaces(const Topology& topo, BoundaryFeatures& out) {
  const std::vector<FaceId>& faces = out.boundary_faces;
  auto index_of = [&](FaceId f) {
    return static_cast<std::size_t>(std::lower_bound(faces.begin(), faces.end(), f) - faces.begin());
  };
  std::vector<std::uint32_t> surface(faces.size(), kNone);  // per boundary face
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < faces.size(); ++seed) {
    if (surface[seed] != kNone) continue;
    const std::uint32_t s = out.surface_count++;
    surface[seed] = s;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const FaceId f = faces[stack.back()];
      stack.pop_back();
      for (EdgeId e : topo.face_edges(f)) {
        if (out.is_feature_edge[e.value]) continue;
        for (FaceId g : boundary_faces_of_edge(topo, e)) {
          const std::size_t i = index_of(g);
          if (surface[i] == kNone) {
            surface[i] = s;
            stack.push_back(i);
          }
        }
      }
    }
  }
  out.surface_faces = Csr<FaceId>::build(out.surface_count, [&](auto emit) {
    for (std::size_t i = 0; i < faces.size(); ++i) emit(surface[i], faces[i]);
  });
  std::vector<std::uint32_t> ids(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) ids[i] = faces[i].value;
  out.surface_of_face = SparseIdMap::from_sorted(topo.face_count(), ids, surface);
}

// Feature vertices: curve ends and junctions (feature valence 1 or 3+), sharp turns of a curve
// (valence 2, unless the features come from tags), and tagged corners. Only the ends of feature
// edges and the tagged corners can be one: (vertex, other end) pairs in feature-edge order per
// vertex, instead of three arrays over all vertices. Returns the per-vertex flag the curve
// tracing stops at.
std::vector<std::uint8_t> find_feature_vertices(const HexMesh& mesh, const Topology& topo,
                                                const FeatureOptions& options,
                                                const std::vector<std::uint8_t>& tagged_corner,
                                                BoundaryFeatures& out) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ends_at;
  ends_at.reserve(2 * out.feature_edges.size());
  for (EdgeId e : out.feature_edges) {
    const auto ends = topo.edge_vertices(e);
    ends_at.emplace_back(ends[0].value, ends[1].value);
    ends_at.emplace_back(ends[1].value, ends[0].value);
  }
  std::stable_sort(ends_at.begin(), ends_at.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::size_t nv = topo.vertex_count();
  std::vector<std::uint8_t> stop(nv, 0);
  std::size_t next = 0;  // first pair of the next vertex in ends_at
  auto consider = [&](std::uint32_t v) {
    std::size_t end = next;
    while (end < ends_at.size() && ends_at[end].first == v) ++end;
    const auto valence = static_cast<std::uint32_t>(end - next);
    bool feature = tagged_corner[v] || valence == 1 || valence >= 3;
    if (!feature && valence == 2 && !options.tags) {
      const Point3 p = mesh.point(VertexId(v));
      const double turn = angle_deg(sub(p, mesh.point(VertexId(ends_at[next].second))),
                                    sub(mesh.point(VertexId(ends_at[next + 1].second)), p));
      feature = turn > options.angle_deg;
    }
    next = end;
    if (feature) {
      stop[v] = 1;
      out.vertices.push_back(VertexId(v));
      out.feature_valence.push_back(valence);
    }
  };
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (tagged_corner[v] || (next < ends_at.size() && ends_at[next].first == v)) consider(v);
  }
  return stop;
}

}  // namespace

// The chains of the feature edges, traced on those edges alone: their ends renumbered in
// increasing order (so every "smaller id" choice of trace_chains is the same) and each edge
// by its index in `edges` (increasing with its id, so the chain numbering is the same too).
// trace_edge_chains would hold an offset per mesh vertex and a chain id per mesh edge (16
// bytes per hex on a grid) for the few boundary edges that are features.
EdgeChains detail::trace_feature_curves(const Topology& topo, std::span<const EdgeId> edges,
                                        std::span<const std::uint8_t> stop) {
  std::vector<VertexId> vertex_of;  // local vertex -> mesh vertex, increasing
  vertex_of.reserve(2 * edges.size());
  for (EdgeId e : edges) {
    for (VertexId v : topo.edge_vertices(e)) vertex_of.push_back(v);
  }
  std::sort(vertex_of.begin(), vertex_of.end());
  vertex_of.erase(std::unique(vertex_of.begin(), vertex_of.end()), vertex_of.end());
  auto local = [&](VertexId v) {
    return VertexId(static_cast<std::uint32_t>(std::lower_bound(vertex_of.begin(), vertex_of.end(), v) - vertex_of.begin()));
  };
  std::vector<std::array<VertexId, 2>> local_ends;
  local_ends.reserve(edges.size());
  std::vector<EdgeId> members;
  members.reserve(edges.size());
  for (EdgeId e : edges) {
    const auto ends = topo.edge_vertices(e);
    local_ends.push_back({local(ends[0]), local(ends[1])});
    members.push_back(EdgeId(static_cast<std::uint32_t>(members.size())));
  }
  std::vector<std::uint8_t> local_stop(vertex_of.size());
  for (std::size_t i = 0; i < vertex_of.size(); ++i) local_stop[i] = stop[vertex_of[i].value];
  EdgeChains c = trace_chains<EdgeId>(
      vertex_of.size(), edges.size(), [&](EdgeId e) -> std::array<VertexId, 2> { return local_ends[e.value]; },
      members, local_stop);
  for (EdgeId& e : c.edges.items) e = edges[e.value];
  for (VertexId& v : c.vertices.items) v = vertex_of[v.value];
  for (EdgeChain& chain : c.chains) {
    chain.front = vertex_of[chain.front.value];
    chain.back = vertex_of[chain.back.value];
  }
  c.chain_of_edge = std::vector<std::uint32_t>();  // local ids; nothing reads it
  return c;
}

BoundaryFeatures detect_features(const HexMesh& mesh, const Topology& topo, const FeatureOptions& options) {
  if (!topo.is_manifold()) throw InvalidMeshError("boundary features need a manifold mesh");
  BoundaryFeatures out;
  out.angle_deg = options.angle_deg;
  out.from_tags = options.tags != nullptr;
  out.boundary_faces = find_boundary_faces(topo);
  out.is_feature_edge.assign(topo.edge_count(), 0);
  std::vector<std::uint8_t> tagged_corner(topo.vertex_count(), 0);
  if (options.tags) {
    mark_tagged_features(topo, *options.tags, out, tagged_corner);
  } else {
    mark_sharp_edges(mesh, topo, options.angle_deg, out);
  }
  for (EdgeId e : topo.edges()) {
    if (out.is_feature_edge[e.value]) out.feature_edges.push_back(e);
  }
  flood_surfaces(topo, out);
  const std::vector<std::uint8_t> stop = find_feature_vertices(mesh, topo, options, tagged_corner, out);
  out.curves = trace_feature_curves(topo, out.feature_edges, stop);
  return out;
}

}  // namespace hexproof
