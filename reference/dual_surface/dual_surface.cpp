#include "reference/dual_surface/dual_surface.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "reference/mesh/errors.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

double distance(const Point3& a, const Point3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

Point3 hex_centroid(const HexMesh& mesh, HexId h) {
  Point3 c;
  for (std::uint32_t v : mesh.hex(h)) {
    const Point3 p = mesh.point(VertexId(v));
    c.x += p.x / 8;
    c.y += p.y / 8;
    c.z += p.z / 8;
  }
  return c;
}

// Cyclic order of the visit (c, d) by its block edges: each block edge is one corner of the
// face, placed on its link, and consecutive ones share a block face, whose patch is the side.
// A link met by two block edges gives a repeated vertex (a block glued to itself), never a
// lost corner. Starts at the first block edge (smallest link) and turns towards the smaller
// next link, as the link ordering below does. False when the block edges do not form one cycle.
// `along` is scratch: the block edges of direction d, so the walk never scans the others.
bool order_by_block_edges(const BaseComplex& bc, ComponentId c, std::uint32_t d, std::vector<std::uint32_t>& along,
                          std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& sides) {
  order.clear();
  sides.clear();
  along.clear();
  const auto all = bc.block_edges(c);
  for (std::uint32_t i = 0; i < all.size(); ++i) {
    if (all[i].direction == d) along.push_back(i);
  }
  const auto count = static_cast<std::uint32_t>(along.size());
  if (count < 3) return false;
  // The other block edge of direction d on block face f, or kNone when not exactly one.
  auto next_on = [&](std::uint32_t from, std::uint32_t f) {
    std::uint32_t found = kNone;
    for (std::uint32_t i : along) {
      if (i == from || (all[i].faces[0] != f && all[i].faces[1] != f)) continue;
      if (found != kNone) return kNone;
      found = i;
    }
    return found;
  };
  const std::uint32_t first = along[0];
  const auto start_faces = all[first].faces;
  const std::uint32_t a = next_on(first, start_faces[0]), b = next_on(first, start_faces[1]);
  if (a == kNone || b == kNone) return false;
  std::uint32_t face = all[b].link < all[a].link ? start_faces[1] : start_faces[0];
  std::uint32_t at = first;
  for (std::uint32_t k = 0; k < count; ++k) {
    order.push_back(all[at].link);
    sides.push_back(bc.block_face_patch(face).value);
    const std::uint32_t next = next_on(at, face);
    if (next == kNone) return false;
    face = all[next].faces[0] == face ? all[next].faces[1] : all[next].faces[0];
    at = next;
  }
  return at == first;
}

// The older ordering by distinct links, for visits whose block edges do not close up (a block
// edge split by a corner): from the smallest link, step to the smaller unvisited link sharing a
// patch of the component with the current one; the side is the smallest such patch.
bool order_by_links(const BaseComplex& bc, ComponentId c, std::span<const std::uint32_t> ring,
                    std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& sides) {
  auto shared_patch = [&](std::uint32_t a, std::uint32_t b) {
    for (PatchId p : bc.component_patches(c)) {
      const auto pl = bc.patch_links(p).raw();
      if (std::find(pl.begin(), pl.end(), a) != pl.end() && std::find(pl.begin(), pl.end(), b) != pl.end()) return p.value;
    }
    return kNone;
  };
  auto share_patch = [&](std::uint32_t a, std::uint32_t b) { return shared_patch(a, b) != kNone; };
  order.assign(1, ring[0]);
  sides.clear();
  if (ring.size() < 3) return false;
  while (order.size() < ring.size()) {
    std::uint32_t next = kNone;
    for (std::uint32_t l : ring) {
      if (std::find(order.begin(), order.end(), l) == order.end() && share_patch(order.back(), l)) {
        next = l;
        break;
      }
    }
    if (next == kNone) return false;
    order.push_back(next);
  }
  if (!share_patch(order.back(), order.front())) return false;
  for (std::size_t k = 0; k < order.size(); ++k) sides.push_back(shared_patch(order[k], order[(k + 1) % order.size()]));
  return true;
}

}  // namespace

Point3 link_point(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc, LinkId link,
                  const Point3& reference) {
  const auto edges = bc.link_edges(link);
  const Link& info = bc.link(link);
  // The link's vertices in walking order from its front.
  auto each_vertex = [&](auto visit) {
    VertexId v = info.front;
    visit(v);
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const auto ends = topo.edge_vertices(edges[i]);
      v = ends[0] == v ? ends[1] : ends[0];
      if (!(info.closed && i + 1 == edges.size())) visit(v);
    }
  };
  if (info.closed) {
    Point3 best;
    double best_d = std::numeric_limits<double>::infinity();
    each_vertex([&](VertexId v) {
      const Point3 p = mesh.point(v);
      const double d = distance(p, reference);
      // Ties (symmetric meshes) go to the first vertex in walking order, whatever the rounding.
      if (d < best_d * (1 - 1e-9)) {
        best_d = d;
        best = p;
      }
    });
    return best;
  }
  // One walk for the segment lengths, then the half-length point: the same sums in the same
  // order as two walks would make. Most links are one or two edges: the buffer is on the stack.
  constexpr std::size_t kInline = 8;
  std::array<Point3, kInline + 1> inline_points;
  std::array<double, kInline> inline_lengths;
  std::vector<Point3> heap_points;
  std::vector<double> heap_lengths;
  if (edges.size() > kInline) {
    heap_points.resize(edges.size() + 1);
    heap_lengths.resize(edges.size());
  }
  Point3* points = edges.size() > kInline ? heap_points.data() : inline_points.data();
  double* lengths = edges.size() > kInline ? heap_lengths.data() : inline_lengths.data();
  std::size_t n = 0;
  double total = 0;
  each_vertex([&](VertexId v) {
    points[n] = mesh.point(v);
    if (n > 0) {
      lengths[n - 1] = distance(points[n - 1], points[n]);
      total += lengths[n - 1];
    }
    ++n;
  });
  const double half = total / 2;
  double run = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double len = lengths[i - 1];
    if (run + len >= half) {
      const Point3& prev = points[i - 1];
      const Point3& p = points[i];
      const double t = len > 0 ? (half - run) / len : 0;
      return {prev.x + t * (p.x - prev.x), prev.y + t * (p.y - prev.y), prev.z + t * (p.z - prev.z)};
    }
    run += len;
  }
  return points[0];
}

SheetLinkTable sheet_link_table(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc,
                                const BaseComplexSheets& sheets) {
  SheetLinkTable t;
  t.position.assign(bc.link_count(), kNone);
  for (SheetId s : sheets.sheet_ids()) {
    const auto links = sheets.links(s).raw();
    for (std::uint32_t k = 0; k < links.size(); ++k) t.position[links[k]] = k;
  }
  t.open_point.resize(bc.link_count());
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(bc.link_count()), 1024),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      for (std::uint32_t l = r.begin(); l < r.end(); ++l) {
                        if (!bc.link(LinkId(l)).closed) t.open_point[l] = link_point(mesh, topo, bc, LinkId(l), {});
                      }
                    });
  return t;
}

DualSurface build_dual_surface(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc,
                               const BaseComplexSheets& sheets, SheetId sheet, const SheetLinkTable& table) {
  DualSurface out;
  out.sheet = sheet;
  const auto links = sheets.links(sheet).raw();  // increasing: vertex k of the surface is links[k]
  auto vertex_of = [&](std::uint32_t l) {
    const std::uint32_t k = table.position[l];
    if (k < links.size() && links[k] == l) return k;
    // A link of another sheet, where the search by value puts it; past the last, it has no
    // vertex here, which the sheet's own links rule out (stopped rather than written past).
    const auto at = static_cast<std::uint32_t>(std::lower_bound(links.begin(), links.end(), l) - links.begin());
    if (at == links.size()) throw InternalError("dual surface: a link ring leaves the sheet's links");
    return at;
  };
  out.vertex_link.assign(sheets.links(sheet).begin(), sheets.links(sheet).end());

  // Sized once: faces are at most the sheet's (component, direction) visits, almost all quads.
  std::size_t slots = 0;
  for (const SheetVisit& visit : sheets.visits(sheet)) slots += visit.multiplicity;
  Csr<std::uint32_t> faces;
  std::vector<std::uint32_t> side_patch;
  faces.offsets.reserve(slots + 1);
  faces.items.reserve(4 * slots);
  side_patch.reserve(4 * slots);
  out.face_component.reserve(slots);
  out.face_direction.reserve(slots);

  // A closed link takes its point near the first hex of the first component of the sheet that
  // contains it (so the four loops of a ring block give one cross-section). Only closed links
  // use it: the component is noted here, its hex centre computed for those alone.
  std::vector<std::uint32_t> reference_component(links.size(), kNone);
  std::vector<std::uint32_t> along, order, sides;
  for (const SheetVisit& visit : sheets.visits(sheet)) {
    const ComponentId c = visit.component;
    if (visit.multiplicity >= 2) out.crossings += visit.multiplicity * (visit.multiplicity - 1) / 2;
    for (std::uint32_t d = 0; d < 3; ++d) {
      if (d >= bc.component(c).directions || sheets.sheet_of(c, d) != sheet) continue;
      ++out.visits;
      const auto ring = bc.component_direction_links(c, d).raw();
      for (std::uint32_t l : ring) {
        const std::uint32_t k = vertex_of(l);
        if (reference_component[k] == kNone) reference_component[k] = c.value;
      }
      if (!order_by_block_edges(bc, c, d, along, order, sides) && !order_by_links(bc, c, ring, order, sides)) {
        out.unordered_components.push_back(c);
        continue;
      }
      for (std::size_t k = 0; k < order.size(); ++k) {
        faces.push_row_item(vertex_of(order[k]));
        // A side is the patch it crosses: two links can share more than one patch.
        side_patch.push_back(sides[k]);
      }
      faces.close_row();
      out.face_component.push_back(c);
      out.face_direction.push_back(d);
    }
  }
  std::vector<double> points(3 * links.size());
  for (std::size_t k = 0; k < links.size(); ++k) {
    const LinkId l(links[k]);
    const std::uint32_t rc = reference_component[k];
    Point3 p = table.open_point[l.value];
    if (bc.link(l).closed) {
      const Point3 reference = rc != kNone ? hex_centroid(mesh, bc.component_hexes(ComponentId(rc))[0]) : Point3{};
      p = link_point(mesh, topo, bc, l, reference);
    }
    points[3 * k] = p.x;
    points[3 * k + 1] = p.y;
    points[3 * k + 2] = p.z;
  }
  out.surface = PolygonSurface::build(std::move(points), std::move(faces), side_patch);
  return out;
}

}  // namespace hexproof
