#include "reference/constraints/features.h"
#include "reference/common/vec3.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reference/mesh/errors.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using namespace vec3;  // NOLINT: the small vector helpers read better unqualified

// The mesh edge joining a and b, or invalid.
EdgeId find_edge(const Topology& topo, std::uint32_t a, std::uint32_t b) {
  if (a >= topo.vertex_count() || b >= topo.vertex_count() || a == b) return EdgeId::invalid();
  for (std::uint32_t h : topo.vertex_hexes(VertexId(a))) {
    for (int le = 0; le < 12; ++le) {
      const EdgeId e = topo.hex_edge(HexId(h), le);
      const auto ends = topo.edge_vertices(e);
      if ((ends[0].value == a && ends[1].value == b) || (ends[0].value == b && ends[1].value == a)) return e;
    }
  }
  return EdgeId::invalid();
}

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

BoundaryFeatures detect_features(const HexMesh& mesh, const Topology& topo, const FeatureOptions& options) {
  if (!topo.is_manifold()) throw InvalidMeshError("boundary features need a manifold mesh");
  BoundaryFeatures out;
  out.angle_deg = options.angle_deg;
  out.from_tags = options.tags != nullptr;
  const std::size_t ne = topo.edge_count(), nf = topo.face_count(), nv = topo.vertex_count();

  for (std::uint32_t f = 0; f < nf; ++f) {
    if (topo.face_on_boundary(FaceId(f))) out.boundary_faces.push_back(FaceId(f));
  }

  // Feature edges.
  out.is_feature_edge.assign(ne, 0);
  std::vector<std::uint8_t> tagged_corner(nv, 0);
  if (options.tags) {
    out.tags_dropped_by_reader = options.tags->dropped;
    for (const auto& t : options.tags->edges) {
      const EdgeId e = find_edge(topo, t[0], t[1]);
      if (!e.valid() || !topo.edge_on_boundary(e)) {
        ++out.tag_edges_not_on_boundary;
        continue;
      }
      out.is_feature_edge[e.value] = 1;
    }
    for (std::uint32_t v : options.tags->corners) {
      if (v >= nv || !topo.vertex_on_boundary(VertexId(v))) {
        ++out.tag_corners_not_on_boundary;
        continue;
      }
      tagged_corner[v] = 1;
    }
  } else {
    for (std::uint32_t e = 0; e < ne; ++e) {
      if (!topo.edge_on_boundary(EdgeId(e))) continue;
      if (boundary_edge_turn_deg(mesh, topo, EdgeId(e)) > options.angle_deg) out.is_feature_edge[e] = 1;
    }
  }
  for (std::uint32_t e = 0; e < ne; ++e) {
    if (out.is_feature_edge[e]) out.feature_edges.push_back(EdgeId(e));
  }

  // Surfaces: boundary faces joined across non-feature boundary edges, flooded from the
  // smallest unvisited face so that surfaces are numbered by their smallest face.
  out.surface_of_face.assign(nf, BoundaryFeatures::kNone);
  std::vector<FaceId> stack;
  for (FaceId seed : out.boundary_faces) {
    if (out.surface_of_face[seed.value] != BoundaryFeatures::kNone) continue;
    const std::uint32_t s = out.surface_count++;
    out.surface_of_face[seed.value] = s;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const FaceId f = stack.back();
      stack.pop_back();
      for (EdgeId e : topo.face_edges(f)) {
        if (out.is_feature_edge[e.value]) continue;
        for (FaceId g : boundary_faces_of_edge(topo, e)) {
          if (out.surface_of_face[g.value] == BoundaryFeatures::kNone) {
            out.surface_of_face[g.value] = s;
            stack.push_back(g);
          }
        }
      }
    }
  }
  out.surface_faces = Csr<FaceId>::build(out.surface_count, [&](auto emit) {
    for (FaceId f : out.boundary_faces) emit(out.surface_of_face[f.value], f);
  });

  // Feature vertices: curve ends and junctions (feature valence 1 or 3+), sharp turns of a
  // curve (valence 2, unless the features come from tags), and tagged corners.
  std::vector<std::uint32_t> valence(nv, 0);
  std::vector<std::uint32_t> first_other(nv, BoundaryFeatures::kNone), second_other(nv, BoundaryFeatures::kNone);
  for (EdgeId e : out.feature_edges) {
    const auto ends = topo.edge_vertices(e);
    for (int k = 0; k < 2; ++k) {
      const std::uint32_t v = ends[k].value, o = ends[1 - k].value;
      if (valence[v] == 0) first_other[v] = o;
      if (valence[v] == 1) second_other[v] = o;
      ++valence[v];
    }
  }
  std::vector<std::uint8_t> stop(nv, 0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    bool feature = tagged_corner[v] || valence[v] == 1 || valence[v] >= 3;
    if (!feature && valence[v] == 2 && !options.tags) {
      const Point3 p = mesh.point(VertexId(v));
      const double turn =
          angle_deg(sub(p, mesh.point(VertexId(first_other[v]))), sub(mesh.point(VertexId(second_other[v])), p));
      feature = turn > options.angle_deg;
    }
    if (feature) {
      stop[v] = 1;
      out.vertices.push_back(VertexId(v));
      out.feature_valence.push_back(valence[v]);
    }
  }
  out.curves = trace_edge_chains(topo, out.feature_edges, stop);
  return out;
}

}  // namespace hexproof
