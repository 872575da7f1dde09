#include "validators/combinatorial_checks.h"

#include <algorithm>
#include <array>
#include <vector>

#include "reference/mesh/reference_cell.h"
#include "validators/parallel_flags.h"
#include "validators/vertex_star.h"

namespace hexproof::validators {
namespace {

using u32 = std::uint32_t;

bool has_repeated_vertex(std::span<const u32, 8> hv) {
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      if (hv[i] == hv[j]) return true;
    }
  }
  return false;
}

// Do two cyclic vertex sequences run through the same cycle in opposite directions?
bool opposite_cycles(const std::array<u32, 4>& s, const std::array<u32, 4>& t) {
  for (int k = 0; k < 4; ++k) {
    bool all = true;
    for (int i = 0; i < 4 && all; ++i) all = t[i] == s[(k - i + 4) % 4];
    if (all) return true;
  }
  return false;
}

std::array<u32, 4> halfface_cycle(const HexMesh& mesh, HalfFace hf) {
  const auto hv = mesh.hex(hf.hex());
  const auto& fv = cell::kFaceVertices[hf.local()];
  return {hv[fv[0]], hv[fv[1]], hv[fv[2]], hv[fv[3]]};
}

// Is the link of v (gathered in `star`) a sphere (no boundary) or a disk (with boundary)?
bool link_is_sphere_or_disk(const validators::VertexStar& star, const Topology& topo, validators::SmallUnionFind& uf,
                            std::vector<u32>& first_triangle_of_edge) {
  const auto triangles = star.triangles();
  const auto edges = star.link_edges();
  bool has_boundary = false;
  for (const validators::LinkEdge& le : edges) {
    if (le.uses > 2) return false;  // a link edge in three triangles: not a surface
    if (le.uses == 1) has_boundary = true;
  }
  for (u32 e : star.link_vertices()) {
    if (!topo.edge_fan_manifold(EdgeId(e))) return false;  // triangles at a link vertex: not one fan
  }
  // Connected: triangles glued along shared link edges.
  uf.reset(triangles.size());
  first_triangle_of_edge.assign(edges.size(), 0xFFFFFFFFu);
  for (u32 t = 0; t < triangles.size(); ++t) {
    for (u32 le : triangles[t].edges) {
      if (first_triangle_of_edge[le] == 0xFFFFFFFFu) {
        first_triangle_of_edge[le] = t;
      } else {
        uf.unite(first_triangle_of_edge[le], t);
      }
    }
  }
  if (uf.components() != 1) return false;
  const auto chi = static_cast<std::int64_t>(star.link_vertices().size()) - static_cast<std::int64_t>(edges.size()) +
                   static_cast<std::int64_t>(triangles.size());
  return chi == (has_boundary ? 1 : 2);
}

}  // namespace

std::int64_t volume_euler_characteristic(const Topology& topo) {
  std::int64_t referenced = 0;
  for (std::size_t v = 0; v < topo.vertex_count(); ++v) {
    if (!topo.vertex_hexes(VertexId(static_cast<u32>(v))).empty()) ++referenced;
  }
  return referenced - static_cast<std::int64_t>(topo.edge_count()) + static_cast<std::int64_t>(topo.face_count()) -
         static_cast<std::int64_t>(topo.hex_count());
}

void add_combinatorial_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report) {
  CheckResult repeated = CheckResult::make("hex_repeated_vertex", "hex", "A hex lists the same vertex at two corners.");
  CheckResult overused =
      CheckResult::make("face_shared_by_more_than_two_hexes", "face", "A face is used by three or more hexes.");
  CheckResult hex_doublet = CheckResult::make("hex_doublet", "hex", "Two hexes share two or more faces.");
  CheckResult interior_doublet = CheckResult::make("interior_face_doublet", "face",
                                                   "Two faces, not both on the boundary, share two or more edges.");
  CheckResult boundary_doublet =
      CheckResult::make("boundary_face_doublet", "face", "Two boundary faces share two or more edges.");
  CheckResult link =
      CheckResult::make("vertex_link_not_sphere_or_disk", "vertex",
                        "The link of an interior vertex is not a sphere, or of a boundary vertex not a disk.");
  CheckResult orientation = CheckResult::make("inconsistent_orientation", "face",
                                              "The two hexes at an interior face do not run through its vertices in "
                                              "opposite cyclic order.");
  CheckResult unreferenced =
      CheckResult::make("unreferenced_vertex", "vertex", "A vertex is used by no hex.", Severity::kWarning);

  // Hexes: repeated vertices, and neighbours met across two or more faces.
  struct HexScratch {
    std::vector<u32> neighbours;
  };
  const std::vector<std::uint8_t> hex_flags =
      validators::parallel_flags<HexScratch>(mesh.hex_count(), [&](std::size_t h, HexScratch& s) {
        const HexId hid(static_cast<u32>(h));
        std::uint8_t out = has_repeated_vertex(mesh.hex(hid)) ? 1 : 0;
        s.neighbours.clear();
        for (int f = 0; f < 6; ++f) {
          for (HalfFace hf : topo.face_halffaces(topo.hex_face(hid, f))) {
            if (hf.hex() != hid) s.neighbours.push_back(hf.hex().value);
          }
        }
        std::sort(s.neighbours.begin(), s.neighbours.end());
        if (std::adjacent_find(s.neighbours.begin(), s.neighbours.end()) != s.neighbours.end()) out |= 2;
        return out;
      });
  for (std::size_t h = 0; h < hex_flags.size(); ++h) {
    if (hex_flags[h] & 1) repeated.add(h);
    if (hex_flags[h] & 2) hex_doublet.add(h);
  }

  // Faces: overuse (recorded by Topology) and orientation across interior faces.
  for (FaceId f : topo.overused_faces()) overused.add(f.value);
  const std::vector<std::uint8_t> face_flags =
      validators::parallel_flags<validators::NoScratch>(topo.face_count(), [&](std::size_t f, validators::NoScratch&) {
        const auto hfs = topo.face_halffaces(FaceId(static_cast<u32>(f)));
        if (hfs.size() != 2) return std::uint8_t{0};
        return std::uint8_t{!opposite_cycles(halfface_cycle(mesh, hfs[0]), halfface_cycle(mesh, hfs[1]))};
      });
  for (std::size_t f = 0; f < face_flags.size(); ++f) {
    if (face_flags[f]) orientation.add(f);
  }

  // Vertices: links and face doublets (two link edges joining the same two link vertices).
  // The parallel pass flags vertices; the rare ones with doublets are revisited in order.
  struct VertexScratch {
    validators::VertexStar star;
    validators::SmallUnionFind uf;
    std::vector<u32> first_triangle_of_edge;
    std::vector<validators::LinkEdge> by_ends;
  };
  // Link edges of the gathered star sorted by their two ends (then face): equal ends side by side.
  auto sort_by_ends = [](VertexScratch& s) {
    s.by_ends.assign(s.star.link_edges().begin(), s.star.link_edges().end());
    std::sort(s.by_ends.begin(), s.by_ends.end(), [](const validators::LinkEdge& x, const validators::LinkEdge& y) {
      return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.face < y.face;
    });
  };
  constexpr std::uint8_t kUnreferenced = 1, kBadLink = 2, kDoublet = 4;
  const std::vector<std::uint8_t> vertex_flags =
      validators::parallel_flags<VertexScratch>(mesh.vertex_count(), [&](std::size_t v, VertexScratch& s) {
        const VertexId vid(static_cast<u32>(v));
        if (topo.vertex_hexes(vid).empty()) return kUnreferenced;
        if (!s.star.gather(mesh, topo, vid)) return std::uint8_t{0};  // hex with a repeated vertex: reported above
        std::uint8_t out = link_is_sphere_or_disk(s.star, topo, s.uf, s.first_triangle_of_edge) ? 0 : kBadLink;
        sort_by_ends(s);
        for (std::size_t i = 0; i + 1 < s.by_ends.size(); ++i) {
          if (s.by_ends[i].a == s.by_ends[i + 1].a && s.by_ends[i].b == s.by_ends[i + 1].b) out |= kDoublet;
        }
        return out;
      });
  VertexScratch s;
  std::vector<u32> interior_doublet_faces, boundary_doublet_faces;
  for (std::size_t v = 0; v < vertex_flags.size(); ++v) {
    if (vertex_flags[v] & kUnreferenced) unreferenced.add(v);
    if (vertex_flags[v] & kBadLink) link.add(v);
    if (!(vertex_flags[v] & kDoublet)) continue;
    s.star.gather(mesh, topo, VertexId(static_cast<u32>(v)));
    sort_by_ends(s);
    const auto& by_ends = s.by_ends;
    for (std::size_t i = 0; i < by_ends.size();) {
      std::size_t j = i;
      while (j < by_ends.size() && by_ends[j].a == by_ends[i].a && by_ends[j].b == by_ends[i].b) ++j;
      for (std::size_t p = i; p < j; ++p) {
        for (std::size_t q = p + 1; q < j; ++q) {
          const u32 f = by_ends[p].face, g = by_ends[q].face;
          const bool both_boundary = topo.face_on_boundary(FaceId(f)) && topo.face_on_boundary(FaceId(g));
          auto& out = both_boundary ? boundary_doublet_faces : interior_doublet_faces;
          out.push_back(f);
          out.push_back(g);
        }
      }
      i = j;
    }
  }
  for (auto* faces : {&interior_doublet_faces, &boundary_doublet_faces}) {
    std::sort(faces->begin(), faces->end());
    faces->erase(std::unique(faces->begin(), faces->end()), faces->end());
  }
  for (u32 f : interior_doublet_faces) interior_doublet.add(f);
  for (u32 f : boundary_doublet_faces) boundary_doublet.add(f);

  report.euler_volume = volume_euler_characteristic(topo);
  for (CheckResult* c :
       {&repeated, &overused, &hex_doublet, &interior_doublet, &boundary_doublet, &link, &orientation, &unreferenced}) {
    report.checks.push_back(std::move(*c));
  }
}

}  // namespace hexproof::validators
