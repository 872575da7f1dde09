#include "generators/cut.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <span>
#include <stdexcept>
#include <string>

#include "generators/dice.h"
#include "generators/pillow.h"
#include "generators/shrink_set.h"
#include "generators/smooth.h"
#include "reference/common/vec3.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/reference_cell.h"
#include "reference/topology/topology.h"
#include "validators/geometric_checks.h"

using namespace hexproof::detail;

using namespace hexproof::validators;

namespace hexproof::generators {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Surface>>>;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;

using vec3::Vec;
using vec3::operator+;
using vec3::operator-;
using vec3::operator*;
using vec3::dot;
using vec3::unit;
Vec at(const std::vector<double>& coords, std::uint32_t v) { return vec3::at(coords, v); }
Vec at(const HexMesh& mesh, std::uint32_t v) { return vec3::at(mesh.coords, v); }
void put(HexMesh& mesh, std::uint32_t v, const Vec& p) {
  std::copy(p.begin(), p.end(), &mesh.coords[3 * std::size_t{v}]);
}

// Gaps (times the interface vertex's shortest edge) tried, widest first, between the surface
// and the interface vertex outside it, and between the surface and the inner copy inside it.
constexpr double kGapFractions[] = {0.25, 0.125, 0.0625, 0.03125, 0.015625, 0.0078125};

// The vertices that move together for one interface vertex: the one that goes onto the
// surface (the interface vertex itself with one sheet, the middle vertex with two), the
// interface vertex and its inner copy.
struct Column {
  std::uint32_t surface_vertex = kNone, outer = kNone, inner = kNone;
  Vec surface_point{};
  Vec normal{};     // of the surface triangle there, turned out of the shrink set
  double edge = 0;  // shortest edge at the interface vertex in the input mesh
  std::array<std::uint32_t, 3> members{};
  std::span<const std::uint32_t> vertices(int layers) const {
    return layers == 1 ? std::span<const std::uint32_t>(members.data(), 2)
                       : std::span<const std::uint32_t>(members.data(), 3);
  }
};

double shortest_edge(const HexMesh& mesh, const Topology& topo, std::uint32_t v) {
  double shortest = 1e300;
  for (std::uint32_t h : topo.vertex_hexes(VertexId(v))) {
    const auto hv = mesh.hex(HexId(h));
    for (int c = 0; c < 8; ++c) {
      if (hv[c] != v) continue;
      for (auto n : cell::kCornerNeighbours[c]) {
        const Vec d = at(mesh, hv[n]) - at(mesh, v);
        shortest = std::min(shortest, std::sqrt(dot(d, d)));
      }
    }
  }
  return shortest;
}

// Flags (FineDual numbering) of the sheets made by the pillow: those of the edges from an
// interface vertex to its inner copy. Several when the interface has several pieces.
std::vector<std::uint8_t> pillow_sheets(const HexMesh& pillowed, const std::vector<std::uint32_t>& copy_of) {
  const Topology topo = Topology::build(pillowed);
  const FineDual dual = FineDual::build(topo);
  std::vector<std::uint8_t> flags(dual.sheet_count(), 0);
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    const auto ends = topo.edge_vertices(EdgeId(e));
    const std::uint32_t a = ends[0].value, b = ends[1].value;
    if ((a < copy_of.size() && copy_of[a] == b) || (b < copy_of.size() && copy_of[b] == a)) {
      flags[dual.sheet_of_edge(EdgeId(e))] = 1;
    }
  }
  return flags;
}

// For each interface vertex v of the diced mesh, the vertex dice put on the old edge
// v-copy_of[v]: the one new vertex (id >= pillowed_vertices, dice appends) joined by an edge
// to both v and its copy. Found through the hexes, not through dice's numbering.
std::vector<std::uint32_t> middles(const HexMesh& diced, const Topology& topo,
                                   const std::vector<std::uint32_t>& copy_of, std::size_t pillowed_vertices) {
  std::vector<std::uint32_t> middle_of(copy_of.size(), kNone);
  std::vector<std::uint32_t> near_v, near_copy;
  auto new_neighbours = [&](std::uint32_t v, std::vector<std::uint32_t>& out) {
    out.clear();
    for (std::uint32_t h : topo.vertex_hexes(VertexId(v))) {
      const auto hv = diced.hex(HexId(h));
      for (int c = 0; c < 8; ++c) {
        if (hv[c] != v) continue;
        for (auto n : cell::kCornerNeighbours[c]) {
          if (hv[n] >= pillowed_vertices) out.push_back(hv[n]);
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  for (std::uint32_t v = 0; v < copy_of.size(); ++v) {
    if (copy_of[v] == kNone) continue;
    new_neighbours(v, near_v);
    new_neighbours(copy_of[v], near_copy);
    std::uint32_t found = kNone;
    std::size_t count = 0;
    for (std::uint32_t w : near_v) {
      if (std::binary_search(near_copy.begin(), near_copy.end(), w)) {
        found = w;
        ++count;
      }
    }
    if (count != 1)
      throw InternalError("cut: the diced pillow edge at vertex " + std::to_string(v) + " has no single middle vertex");
    middle_of[v] = found;
  }
  return middle_of;
}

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
      throw InputError("cut: the surface is not a manifold triangle mesh");
    }
  }
  if (m.faces().empty() || !CGAL::is_closed(m)) throw InputError("cut: the surface is not closed");
  return m;
}

// One column per interface vertex off the mesh boundary: the vertices that move together.
// One sheet: the interface vertex onto the surface, its inner copy keeping its offset. Two
// sheets: the middle vertex onto the surface, the interface vertex and its inner copy pushed
// (along the surface normal) to stay a gap outside and inside the surface. Counts the
// interface vertices, and those on the mesh boundary (kept there), in `r`.
std::vector<Column> make_columns(const HexMesh& mesh, const Topology& before, const Surface& s, const HexMesh& out,
                                 const std::vector<std::uint32_t>& copy_of, const std::vector<std::uint32_t>& middle_of,
                                 int layers, CutResult& r) {
  Tree tree(faces(s).first, faces(s).second, s);
  tree.accelerate_distance_queries();
  std::vector<Column> columns;
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (copy_of[v] == kNone) continue;
    ++r.interface_vertices;
    if (before.vertex_on_boundary(VertexId(v))) {
      ++r.on_mesh_boundary;
      continue;
    }
    Column c;
    c.surface_vertex = layers == 1 ? v : middle_of[v];
    c.outer = v;
    c.inner = copy_of[v];
    c.members = {c.surface_vertex, c.outer, c.inner};
    if (layers == 1) c.members = {v, copy_of[v], kNone};
    const Vec p = at(out, c.surface_vertex);
    const auto [q, face] = tree.closest_point_and_primitive(Point(p[0], p[1], p[2]));
    c.surface_point = {q.x(), q.y(), q.z()};
    // The surface may be oriented either way: the pillow direction tells outside from inside.
    const auto h = s.halfedge(face);
    const Point a = s.point(s.source(h)), b = s.point(s.target(h)), d = s.point(s.target(s.next(h)));
    const Kernel::Vector_3 fn = CGAL::cross_product(b - a, d - a);
    const Vec pillow_dir = at(out, v) - at(out, copy_of[v]);
    const Vec n = unit({fn.x(), fn.y(), fn.z()});
    c.normal = dot(n, pillow_dir) < 0 ? -1.0 * n : n;
    c.edge = shortest_edge(mesh, before, v);
    columns.push_back(c);
  }
  return columns;
}

// Moves the columns towards the surface as far as their hexes stay positive: every column a
// fraction t of the way (and, with two sheets, a gap choice), first backed off together until
// no hex fails, then grown back one by one.
class ColumnMover {
 public:
  ColumnMover(HexMesh& out, const Topology& topo, std::vector<Column> columns, const CutOptions& options)
      : out_(out),
        topo_(topo),
        columns_(std::move(columns)),
        layers_(options.layers),
        backoff_rounds_(options.backoff_rounds),
        gaps_(options.layers == 1 ? 1 : std::size(kGapFractions)),
        start_(out.coords),
        t_(columns_.size(), 1.0),
        gap_(columns_.size(), 0),
        column_of_(out.vertex_count(), kNone) {
    // Hexes touched by a move, each once, and the column of each moving vertex.
    for (std::uint32_t i = 0; i < columns_.size(); ++i) {
      for (std::uint32_t w : columns_[i].vertices(layers_)) {
        column_of_[w] = i;
        for (std::uint32_t h : topo_.vertex_hexes(VertexId(w))) touched_.push_back(h);
      }
    }
    std::sort(touched_.begin(), touched_.end());
    touched_.erase(std::unique(touched_.begin(), touched_.end()), touched_.end());
  }

  // A failing hex first narrows the gap of its columns (two sheets), then halves their moves,
  // and after backoff_rounds halvings drops them.
  void back_off() {
    const int rounds = backoff_rounds_ + static_cast<int>(gaps_) - 1;
    for (int round = 0;; ++round) {
      for (std::uint32_t i = 0; i < columns_.size(); ++i) place(columns_[i], t_[i], gap_[i]);
      bool any_bad = false;
      for (std::uint32_t h : touched_) {
        if (hex_geometry(hex_points(out_, HexId(h))).scaled_jacobian > 0) continue;
        any_bad = true;
        for (std::uint32_t w : out_.hex(HexId(h))) {
          const std::uint32_t i = column_of_[w];
          if (i == kNone) continue;
          if (gap_[i] + 1 < gaps_) {
            ++gap_[i];
          } else {
            t_[i] = round + 1 >= rounds ? 0.0 : t_[i] * 0.5;
          }
        }
      }
      if (!any_bad) break;
      if (round > rounds) {
        // Every failing move has been dropped: the pillow's own geometry is all that is left.
        throw InternalError("cut: hexes stay inverted with every move undone");
      }
    }
  }

  // The halving above is coarse (every corner of a failing hex backs off); grow each move back
  // on its own, greedily in column order, to the largest fraction (then the widest gap) its
  // hexes allow. With one sheet, where interface quads meet at a re-entrant edge or corner of
  // the shrink set, the outside hex there would have two or three faces on the smooth surface,
  // so full moves are impossible for some vertices; with two sheets the outer layer takes that
  // bend and the interface vertex only needs room a gap outside the surface.
  void grow_back() {
    static constexpr double kFractions[] = {1.0, 0.875, 0.75, 0.625, 0.5, 0.375, 0.25, 0.125};
    for (int pass = 0; pass < 2; ++pass) {
      for (std::uint32_t i = 0; i < columns_.size(); ++i) {
        const double was_t = t_[i];
        const std::size_t was_gap = gap_[i];
        bool found = false;
        for (double f : kFractions) {
          if (f < was_t) break;
          for (std::size_t g = 0; g < gaps_ && !found; ++g) {
            if (f == was_t && g >= was_gap) break;  // not better than what it has
            place(columns_[i], f, g);
            if (positive_at(columns_[i])) {
              t_[i] = f;
              gap_[i] = g;
              found = true;
            }
          }
          if (found) break;
        }
        place(columns_[i], t_[i], gap_[i]);
      }
    }
  }

  void count(CutResult& r) const {
    for (std::uint32_t i = 0; i < columns_.size(); ++i) {
      if (t_[i] == 1.0) {
        ++r.projected;
        r.projected_vertices.push_back(columns_[i].surface_vertex);
      } else if (t_[i] > 0) {
        ++r.partly_projected;
      } else {
        ++r.not_projected;
      }
    }
  }

  const std::vector<Column>& columns() const { return columns_; }

 private:
  // Position of every vertex of column c for move fraction t and gap choice g.
  void place(const Column& c, double t, std::size_t g) {
    const Vec q = c.surface_point, v0 = at(start_, c.outer), c0 = at(start_, c.inner);
    if (layers_ == 1) {
      const Vec moved = v0 + t * (q - v0);
      put(out_, c.outer, moved);
      put(out_, c.inner, moved + (c0 - v0));
      return;
    }
    const Vec m0 = at(start_, c.surface_vertex);
    const Vec n = c.normal;
    const double gap = kGapFractions[g] * c.edge;
    const Vec v1 = v0 + std::max(0.0, gap - dot(v0 - q, n)) * n;
    const Vec c1 = c0 - std::max(0.0, gap - dot(q - c0, n)) * n;
    put(out_, c.surface_vertex, m0 + t * (q - m0));
    put(out_, c.outer, v0 + t * (v1 - v0));
    put(out_, c.inner, c0 + t * (c1 - c0));
  }

  bool positive_at(const Column& c) const {
    for (std::uint32_t w : c.vertices(layers_)) {
      for (std::uint32_t h : topo_.vertex_hexes(VertexId(w))) {
        if (!(hex_geometry(hex_points(out_, HexId(h))).scaled_jacobian > 0)) return false;
      }
    }
    return true;
  }

  HexMesh& out_;
  const Topology& topo_;
  std::vector<Column> columns_;
  int layers_;
  int backoff_rounds_;
  std::size_t gaps_;
  std::vector<double> start_;  // the coordinates before any move
  std::vector<double> t_;
  std::vector<std::size_t> gap_;
  std::vector<std::uint32_t> column_of_;
  std::vector<std::uint32_t> touched_;
};

// Only the inner copies (new vertices [nv, pillowed_vertices)) are smoothed: the middle
// vertices are on the surface, the interface vertices belong to the rest of the mesh.
void smooth_after_cut(HexMesh& out, const Topology& topo, const std::vector<Column>& columns, std::size_t nv,
                      std::size_t pillowed_vertices, const CutOptions& options) {
  std::vector<std::uint32_t> inner;
  for (auto v = static_cast<std::uint32_t>(nv); v < pillowed_vertices; ++v) {
    if (!topo.vertex_on_boundary(VertexId(v))) inner.push_back(v);
  }
  smooth_vertices(out, topo, inner, options.smooth_passes);
  if (options.layers == 2) {
    // Where a gap had to narrow, the hexes beside it are flat: a smoothing that keeps a move
    // only when the worst hex at the vertex gets no worse lifts them, over the interface
    // vertices and inner copies (the middle vertices stay on the surface).
    std::vector<std::uint32_t> layer;
    for (const Column& c : columns) {
      layer.push_back(c.outer);
      layer.push_back(c.inner);
    }
    smooth_vertices(out, topo, layer, options.smooth_passes, SmoothRule::kNoWorse);
  }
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
  if (options.layers != 1 && options.layers != 2) throw UsageError("cut: layers must be 1 or 2");
  const Surface s = to_cgal(surface);
  const std::vector<std::uint8_t> shrink = hexes_inside_surface(mesh, surface);
  CutResult r;
  r.shrink_hexes = static_cast<std::size_t>(std::count(shrink.begin(), shrink.end(), 1));
  if (r.shrink_hexes == 0) throw UsageError("cut: no hex centroid is inside the surface");
  if (r.shrink_hexes == mesh.hex_count()) throw UsageError("cut: every hex centroid is inside the surface");
  const Topology before = Topology::build(mesh);
  if (!before.is_manifold()) throw InputError("cut: the mesh is not manifold");
  r.interface_quads = pillowed_quad_count(mesh, shrink, false);

  // The new sheets: the pillow, diced in two for the two-sheet form.
  std::vector<std::uint32_t> copy_of;
  r.mesh = pillow(mesh, shrink, {false, options.inset, 0}, &copy_of);
  const std::size_t pillowed_vertices = r.mesh.vertex_count();
  if (options.layers == 2) r.mesh = dice(r.mesh, 2, pillow_sheets(r.mesh, copy_of));
  HexMesh& out = r.mesh;
  const Topology topo = Topology::build(out);
  std::vector<std::uint32_t> middle_of;  // interface vertex -> vertex between the two new sheets
  if (options.layers == 2) middle_of = middles(out, topo, copy_of, pillowed_vertices);

  ColumnMover mover(out, topo, make_columns(mesh, before, s, out, copy_of, middle_of, options.layers, r), options);
  mover.back_off();
  mover.grow_back();
  mover.count(r);
  if (options.smooth_passes > 0) {
    smooth_after_cut(out, topo, mover.columns(), mesh.vertex_count(), pillowed_vertices, options);
  }
  return r;
}

}  // namespace hexproof::generators
