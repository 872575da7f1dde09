#include "validators/combinatorial_checks.h"

#include <algorithm>
#include <array>
#include <vector>

#include "reference/mesh/reference_cell.h"
#include "validators/parallel_flags.h"
#include "validators/simple_star.h"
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

}  // namespace

std::int64_t volume_euler_characteristic(const Topology& topo) {
  std::int64_t referenced = 0;
  for (VertexId v : topo.vertices()) {
    if (!topo.vertex_hexes(v).empty()) ++referenced;
  }
  return referenced - static_cast<std::int64_t>(topo.edge_count()) + static_cast<std::int64_t>(topo.face_count()) -
         static_cast<std::int64_t>(topo.hex_count());
}

namespace {

constexpr std::uint8_t kRepeatedVertex = 1, kHexDoublet = 2;

// Whether a list has two equal entries: pairwise for the few neighbours of a hex across faces in
// at most two hexes (six, or twelve with repeated vertices), sorted otherwise.
bool has_repeat(std::vector<u32>& list) {
  if (list.size() <= 12) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        if (list[i] == list[j]) return true;
      }
    }
    return false;
  }
  std::sort(list.begin(), list.end());
  return std::adjacent_find(list.begin(), list.end()) != list.end();
}

// Per hex: repeated vertices, and neighbours met across two or more faces.
std::vector<std::uint8_t> hex_flags(const HexMesh& mesh, const Topology& topo) {
  struct Scratch {
    std::vector<u32> neighbours;
  };
  return parallel_flags<Scratch>(mesh.hex_count(), [&](std::size_t h, Scratch& s) {
    const HexId hid(static_cast<u32>(h));
    std::uint8_t out = has_repeated_vertex(mesh.hex(hid)) ? kRepeatedVertex : 0;
    s.neighbours.clear();
    for (int f = 0; f < 6; ++f) {
      for (HalfFace hf : topo.face_halffaces(topo.hex_face(hid, f))) {
        if (hf.hex() != hid) s.neighbours.push_back(hf.hex().value);
      }
    }
    if (has_repeat(s.neighbours)) out |= kHexDoublet;
    return out;
  });
}

// Per face: 1 when the two hexes at an interior face do not run through it in opposite order.
std::vector<std::uint8_t> orientation_flags(const HexMesh& mesh, const Topology& topo) {
  return parallel_flags<NoScratch>(topo.face_count(), [&](std::size_t f, NoScratch&) {
    const auto hfs = topo.face_halffaces(FaceId(static_cast<u32>(f)));
    if (hfs.size() != 2) return std::uint8_t{0};
    return std::uint8_t{!opposite_cycles(halfface_cycle(mesh, hfs[0]), halfface_cycle(mesh, hfs[1]))};
  });
}

constexpr std::uint8_t kUnreferenced = 1, kBadLink = 2, kDoublet = 4;

struct VertexScratch {
  SimpleStar simple;
  VertexStar star;
  detail::UnionFind uf;
  std::vector<u32> first_triangle_of_edge;
  std::vector<LinkEdge> by_ends;
};

// Link edges of the gathered star sorted by their two ends (then face): equal ends side by side.
void sort_by_ends(VertexScratch& s) {
  s.by_ends.assign(s.star.link_edges().begin(), s.star.link_edges().end());
  std::sort(s.by_ends.begin(), s.by_ends.end(), [](const LinkEdge& x, const LinkEdge& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.face < y.face;
  });
}

// Per vertex: unreferenced, link not a sphere or disk, face doublet (two link edges joining the
// same two link vertices). Without repeated vertices (`simple`) the link tests read Topology
// directly (simple_star.h); otherwise the star is gathered.
std::vector<std::uint8_t> vertex_flags(const HexMesh& mesh, const Topology& topo, bool simple) {
  return parallel_flags<VertexScratch>(mesh.vertex_count(), [&](std::size_t v, VertexScratch& s) {
    const VertexId vid(static_cast<u32>(v));
    if (topo.vertex_hexes(vid).empty()) return kUnreferenced;
    if (simple) {
      const SimpleStarAnswer a = s.simple.test(mesh, topo, vid);
      return static_cast<std::uint8_t>((a.link_ok ? 0 : kBadLink) | (a.has_doublet ? kDoublet : 0));
    }
    if (!s.star.gather(mesh, topo, vid)) return std::uint8_t{0};  // hex with a repeated vertex: reported above
    std::uint8_t out = link_is_sphere_or_disk(s.star, topo, s.uf, s.first_triangle_of_edge) ? 0 : kBadLink;
    sort_by_ends(s);
    for (std::size_t i = 0; i + 1 < s.by_ends.size(); ++i) {
      if (s.by_ends[i].a == s.by_ends[i + 1].a && s.by_ends[i].b == s.by_ends[i + 1].b) out |= kDoublet;
    }
    return out;
  });
}

// The faces of the doublets at the (rare) flagged vertices, revisited in order: each pair of
// faces with the same two link ends, split by whether both are on the boundary; sorted, unique.
void doublet_faces(const HexMesh& mesh, const Topology& topo, const std::vector<std::uint8_t>& flags,
                   std::vector<u32>& interior, std::vector<u32>& boundary) {
  VertexScratch s;
  for (std::size_t v = 0; v < flags.size(); ++v) {
    if (!(flags[v] & kDoublet)) continue;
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
          auto& out = both_boundary ? boundary : interior;
          out.push_back(f);
          out.push_back(g);
        }
      }
      i = j;
    }
  }
  for (auto* faces : {&interior, &boundary}) {
    std::sort(faces->begin(), faces->end());
    faces->erase(std::unique(faces->begin(), faces->end()), faces->end());
  }
}

}  // namespace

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

  const std::vector<std::uint8_t> hexes = hex_flags(mesh, topo);
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    if (hexes[h] & kRepeatedVertex) repeated.add(h);
    if (hexes[h] & kHexDoublet) hex_doublet.add(h);
  }
  for (FaceId f : topo.overused_faces()) overused.add(f.value);  // recorded by Topology
  const std::vector<std::uint8_t> faces = orientation_flags(mesh, topo);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces[f]) orientation.add(f);
  }
  const bool simple = std::none_of(hexes.begin(), hexes.end(), [](std::uint8_t f) { return (f & kRepeatedVertex) != 0; });
  const std::vector<std::uint8_t> vertices = vertex_flags(mesh, topo, simple);
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (vertices[v] & kUnreferenced) unreferenced.add(v);
    if (vertices[v] & kBadLink) link.add(v);
  }
  std::vector<u32> interior_faces, boundary_faces;
  doublet_faces(mesh, topo, vertices, interior_faces, boundary_faces);
  for (u32 f : interior_faces) interior_doublet.add(f);
  for (u32 f : boundary_faces) boundary_doublet.add(f);

  report.euler_volume = volume_euler_characteristic(topo);
  for (CheckResult* c :
       {&repeated, &overused, &hex_doublet, &interior_doublet, &boundary_doublet, &link, &orientation, &unreferenced}) {
    report.checks.push_back(std::move(*c));
  }
}

}  // namespace hexproof::validators
