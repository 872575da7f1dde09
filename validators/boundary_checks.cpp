#include "validators/boundary_checks.h"

#include <algorithm>
#include <bit>
#include <vector>

#include "reference/mesh/reference_cell.h"
#include "validators/parallel_flags.h"
#include "validators/vertex_star.h"

namespace hexproof::validators {
namespace {

using u32 = std::uint32_t;

// The distinct boundary faces at an edge, in increasing order, read from its fan. Callers ask
// this of every edge rather than only those Topology flags as boundary, so that an edge of a
// hex with repeated vertices (whose fan may see a boundary face twice) is not missed.
void boundary_faces_at_edge(const Topology& topo, EdgeId e, std::vector<u32>& out) {
  out.clear();
  // A boundary face through e has both ends of e among its vertices, which are boundary
  // vertices: on a large mesh most edges stop here.
  const auto ends = topo.edge_vertices(e);
  if (!topo.vertex_on_boundary(ends[0]) || !topo.vertex_on_boundary(ends[1])) return;
  for (FanSlot s : topo.edge_fan(e)) {
    for (FaceId f : {topo.fan_face_before(s), topo.fan_face_after(s)}) {
      if (topo.face_on_boundary(f)) out.push_back(f.value);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

// Rank over a bit set: maps a boundary face id to 0..boundary_face_count-1 with 1/8 byte per
// face plus 4 bytes per 64 faces, instead of a 4-byte index per face.
class BoundaryFaceIndex {
 public:
  explicit BoundaryFaceIndex(const Topology& topo) {
    const std::size_t nf = topo.face_count();
    bits_.assign((nf + 63) / 64, 0);
    for (FaceId f : topo.faces()) {
      if (topo.face_on_boundary(f)) bits_[f.value / 64] |= std::uint64_t{1} << (f.value % 64);
    }
    before_.resize(bits_.size());
    u32 running = 0;
    for (std::size_t w = 0; w < bits_.size(); ++w) {
      before_[w] = running;
      running += static_cast<u32>(std::popcount(bits_[w]));
    }
  }
  u32 operator()(u32 face) const {
    const std::uint64_t below = bits_[face / 64] & ((std::uint64_t{1} << (face % 64)) - 1);
    return before_[face / 64] + static_cast<u32>(std::popcount(below));
  }

 private:
  std::vector<std::uint64_t> bits_;
  std::vector<u32> before_;
};

// Union-find over boundary faces with path halving; roots are the smallest member.
class FaceUnionFind {
 public:
  explicit FaceUnionFind(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<u32>(i);
  }
  u32 find(u32 x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(u32 a, u32 b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent_[a] = b;
  }

 private:
  std::vector<u32> parent_;
};

}  // namespace

std::vector<std::int64_t> boundary_euler_characteristics(const HexMesh& mesh, const Topology& topo) {
  const BoundaryFaceIndex index(topo);
  const std::size_t nb = topo.boundary_face_count();
  FaceUnionFind uf(nb);
  std::vector<u32> faces;
  for (std::size_t e = 0; e < topo.edge_count(); ++e) {
    const EdgeId eid(static_cast<u32>(e));
    boundary_faces_at_edge(topo, eid, faces);
    for (std::size_t i = 1; i < faces.size(); ++i) uf.unite(index(faces[0]), index(faces[i]));
  }
  // Components numbered by their smallest boundary face (the root, since roots are minimal and
  // boundary-face indices increase with face ids).
  std::vector<u32> component_of_root(nb, 0xFFFFFFFFu);
  std::vector<std::int64_t> chi;
  for (u32 i = 0; i < nb; ++i) {
    const u32 r = uf.find(i);
    if (component_of_root[r] == 0xFFFFFFFFu) {
      component_of_root[r] = static_cast<u32>(chi.size());
      chi.push_back(0);
    }
    chi[component_of_root[r]] += 1;  // F
  }
  auto component = [&](u32 face) { return component_of_root[uf.find(index(face))]; };
  for (std::size_t e = 0; e < topo.edge_count(); ++e) {
    const EdgeId eid(static_cast<u32>(e));
    boundary_faces_at_edge(topo, eid, faces);
    if (!faces.empty()) chi[component(faces[0])] -= 1;  // E
  }
  std::vector<u32> components;
  for (std::size_t v = 0; v < topo.vertex_count(); ++v) {
    const VertexId vid(static_cast<u32>(v));
    if (!topo.vertex_on_boundary(vid)) continue;
    components.clear();
    for (u32 h : topo.vertex_hexes(vid)) {
      const auto hv = mesh.hex(HexId(h));
      for (int c = 0; c < 8; ++c) {
        if (hv[c] != v) continue;
        for (int k = 0; k < 3; ++k) {
          const FaceId f = topo.hex_face(HexId(h), corner_tables().faces[c][k]);
          if (topo.face_on_boundary(f)) components.push_back(component(f.value));
        }
      }
    }
    std::sort(components.begin(), components.end());
    components.erase(std::unique(components.begin(), components.end()), components.end());
    for (u32 c : components) chi[c] += 1;  // V
  }
  return chi;
}

std::vector<std::uint8_t> boundary_star_flags(const HexMesh& mesh, const Topology& topo) {
  struct Scratch {
    VertexStar star;
    SmallUnionFind uf;
    std::vector<u32> degree;
  };
  return parallel_flags<Scratch>(topo.vertex_count(), [&](std::size_t v, Scratch& s) {
    const VertexId vid(static_cast<u32>(v));
    if (!topo.vertex_on_boundary(vid) || !s.star.gather(mesh, topo, vid)) return std::uint8_t{0};
    const BoundaryStarShape shape = boundary_star_shape(s.star, topo, s.uf, s.degree);
    const bool pinched = shape.min_degree == 2 && shape.max_degree == 2 && shape.components > 1;
    return static_cast<std::uint8_t>((pinched ? kPinchedStar : 0) | (shape.one_cycle() ? 0 : kStarNotOneCycle));
  });
}

void add_boundary_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report) {
  add_boundary_checks(mesh, topo, boundary_star_flags(mesh, topo), report);
}

void add_boundary_checks(const HexMesh& mesh, const Topology& topo, const std::vector<std::uint8_t>& star_flags,
                         ValidationReport& report) {
  CheckResult edges = CheckResult::make("boundary_edge_not_in_two_faces", "edge",
                                        "A boundary edge lies in a number of boundary faces other than two.");
  CheckResult vertices =
      CheckResult::make("boundary_vertex_not_one_cycle", "vertex",
                        "The boundary faces around a boundary vertex form two or more cycles (a pinched vertex).");

  struct EdgeScratch {
    std::vector<u32> faces;
  };
  const std::vector<std::uint8_t> edge_flags =
      parallel_flags<EdgeScratch>(topo.edge_count(), [&](std::size_t e, EdgeScratch& s) {
        boundary_faces_at_edge(topo, EdgeId(static_cast<u32>(e)), s.faces);
        return std::uint8_t{!s.faces.empty() && s.faces.size() != 2};
      });
  for (std::size_t e = 0; e < edge_flags.size(); ++e) {
    if (edge_flags[e]) edges.add(e);
  }
  // Only the pinch is this check's business; an edge with other than two boundary faces is
  // reported by boundary_edge_not_in_two_faces.
  for (std::size_t v = 0; v < star_flags.size(); ++v) {
    if (star_flags[v] & kPinchedStar) vertices.add(v);
  }

  report.euler_boundary = boundary_euler_characteristics(mesh, topo);
  report.checks.push_back(std::move(edges));
  report.checks.push_back(std::move(vertices));
}

}  // namespace hexproof::validators
