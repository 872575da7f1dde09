#include "generators/cut.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <stdexcept>

#include "generators/pillow.h"
#include "generators/shrink_set.h"
#include "generators/smooth.h"
#include "reference/topology/topology.h"
#include "validators/geometric_checks.h"

namespace hexproof {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Surface>>>;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;

Surface to_cgal(const TriangleSurface& s) {
  Surface m;
  std::vector<Surface::Vertex_index> v;
  v.reserve(s.points.size() / 3);
  for (std::size_t p = 0; p < s.points.size() / 3; ++p) {
    v.push_back(m.add_vertex(Point(s.points[3 * p], s.points[3 * p + 1], s.points[3 * p + 2])));
  }
  for (const auto& t : s.triangles) {
    if (t[0] >= v.size() || t[1] >= v.size() || t[2] >= v.size() ||
        m.add_face(v[t[0]], v[t[1]], v[t[2]]) == Surface::null_face()) {
      throw std::invalid_argument("cut: the surface is not a manifold triangle mesh");
    }
  }
  if (m.faces().empty() || !CGAL::is_closed(m)) throw std::invalid_argument("cut: the surface is not closed");
  return m;
}

}  // namespace

std::vector<std::uint8_t> hexes_inside_surface(const HexMesh& mesh, const TriangleSurface& surface) {
  const Surface s = to_cgal(surface);
  const CGAL::Side_of_triangle_mesh<Surface, Kernel> side(s);
  std::vector<std::uint8_t> in(mesh.hex_count(), 0);
  for (std::size_t h = 0; h < in.size(); ++h) {
    const Point3 c = hex_centroid(mesh, HexId(static_cast<std::uint32_t>(h)));
    in[h] = side(Point(c.x, c.y, c.z)) == CGAL::ON_BOUNDED_SIDE;
  }
  return in;
}

CutResult cut(const HexMesh& mesh, const TriangleSurface& surface, const CutOptions& options) {
  const Surface s = to_cgal(surface);
  const std::vector<std::uint8_t> shrink = hexes_inside_surface(mesh, surface);
  CutResult r;
  r.shrink_hexes = static_cast<std::size_t>(std::count(shrink.begin(), shrink.end(), 1));
  if (r.shrink_hexes == 0) throw std::invalid_argument("cut: no hex centroid is inside the surface");
  if (r.shrink_hexes == mesh.hex_count()) throw std::invalid_argument("cut: every hex centroid is inside the surface");
  const Topology before = Topology::build(mesh);
  if (!before.is_manifold()) throw std::invalid_argument("cut: the mesh is not manifold");
  r.interface_quads = pillowed_quad_count(mesh, shrink, false);

  std::vector<std::uint32_t> copy_of;
  r.mesh = pillow(mesh, shrink, {false, options.inset, 0}, &copy_of);
  HexMesh& out = r.mesh;
  const std::size_t nv = mesh.vertex_count();

  // Each inner copy keeps the offset from its vertex that pillow gave it.
  std::vector<double> offset(3 * nv, 0.0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (copy_of[v] == kNone) continue;
    for (int k = 0; k < 3; ++k)
      offset[3 * v + k] = out.coords[3 * std::size_t{copy_of[v]} + k] - mesh.coords[3 * v + k];
  }
  Tree tree(faces(s).first, faces(s).second, s);
  tree.accelerate_distance_queries();
  std::vector<std::uint32_t> movers;  // interface vertices off the mesh boundary, increasing id
  std::vector<double> target(3 * nv, 0.0), t(nv, 0.0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (copy_of[v] == kNone) continue;
    ++r.interface_vertices;
    if (before.vertex_on_boundary(VertexId(v))) {
      ++r.on_mesh_boundary;
      continue;
    }
    const Point q = tree.closest_point(Point(mesh.coords[3 * v], mesh.coords[3 * v + 1], mesh.coords[3 * v + 2]));
    target[3 * v] = q.x();
    target[3 * v + 1] = q.y();
    target[3 * v + 2] = q.z();
    t[v] = 1.0;
    movers.push_back(v);
  }
  auto place = [&](std::uint32_t v) {
    for (int k = 0; k < 3; ++k) {
      const double p = mesh.coords[3 * v + k] + t[v] * (target[3 * v + k] - mesh.coords[3 * v + k]);
      out.coords[3 * v + k] = p;
      out.coords[3 * std::size_t{copy_of[v]} + k] = p + offset[3 * v + k];
    }
  };
  const Topology topo = Topology::build(out);
  // Hexes touched by a move (at a mover or its inner copy), each once.
  std::vector<std::uint32_t> touched;
  for (std::uint32_t v : movers) {
    for (std::uint32_t w : {v, copy_of[v]}) {
      for (std::uint32_t h : topo.vertex_hexes(VertexId(w))) touched.push_back(h);
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  std::vector<std::uint32_t> mover_of(out.vertex_count(), kNone);  // mover (or its copy) -> mover
  for (std::uint32_t v : movers) mover_of[v] = mover_of[copy_of[v]] = v;

  for (int round = 0;; ++round) {
    for (std::uint32_t v : movers) place(v);
    bool any_bad = false;
    for (std::uint32_t h : touched) {
      if (hex_geometry(hex_points(out, HexId(h))).scaled_jacobian > 0) continue;
      any_bad = true;
      for (std::uint32_t w : out.hex(HexId(h))) {
        const std::uint32_t v = mover_of[w];
        if (v != kNone) t[v] = round + 1 >= options.backoff_rounds ? 0.0 : t[v] * 0.5;
      }
    }
    if (!any_bad) break;
    if (round > options.backoff_rounds) {
      // Every failing move has been dropped: the pillow's own geometry is all that is left.
      throw std::logic_error("cut: hexes stay inverted with every move undone");
    }
  }
  // The halving above is coarse (every corner of a failing hex backs off); grow each move back
  // on its own, greedily in vertex order, to the largest fraction its hexes allow. Where three
  // interface quads meet at a re-entrant corner of the shrink set, the outside hex there would
  // have three faces on the smooth surface, so full moves are impossible for some vertices.
  static constexpr double kFractions[] = {1.0, 0.875, 0.75, 0.625, 0.5, 0.375, 0.25, 0.125};
  auto positive_at = [&](std::uint32_t v) {
    for (std::uint32_t w : {v, copy_of[v]}) {
      for (std::uint32_t h : topo.vertex_hexes(VertexId(w))) {
        if (!(hex_geometry(hex_points(out, HexId(h))).scaled_jacobian > 0)) return false;
      }
    }
    return true;
  };
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint32_t v : movers) {
      const double was = t[v];
      for (double f : kFractions) {
        if (f <= was) break;
        t[v] = f;
        place(v);
        if (positive_at(v)) break;
        t[v] = was;
      }
      place(v);
    }
  }
  for (std::uint32_t v : movers) {
    if (t[v] == 1.0) {
      ++r.projected;
      r.projected_vertices.push_back(v);
    } else if (t[v] > 0) {
      ++r.partly_projected;
    } else {
      ++r.not_projected;
    }
  }
  if (options.smooth_passes > 0) {
    std::vector<std::uint32_t> inner;
    for (auto v = static_cast<std::uint32_t>(nv); v < out.vertex_count(); ++v) {
      if (!topo.vertex_on_boundary(VertexId(v))) inner.push_back(v);
    }
    smooth_vertices(out, topo, inner, options.smooth_passes);
  }
  return r;
}

}  // namespace hexproof
