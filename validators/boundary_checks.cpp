#include "validators/boundary_checks.h"

#include <vector>

#include <tbb/parallel_for.h>

#include "reference/common/union_find.h"
#include "reference/mesh/reference_cell.h"
#include "validators/boundary_surface.h"
#include "validators/parallel_flags.h"
#include "validators/vertex_star.h"

namespace hexproof::validators {
namespace {

using u32 = std::uint32_t;

}  // namespace

std::vector<std::int64_t> boundary_euler_characteristics(const Topology& topo) {
  return boundary_euler_characteristics(topo, BoundarySurface(topo));
}

std::vector<std::int64_t> boundary_euler_characteristics(const Topology& topo, const BoundarySurface& surface) {
  const std::size_t nb = surface.faces().size();
  detail::UnionFind uf(nb);
  for (std::size_t r = 0; r < surface.run_count(); ++r) {
    for (std::size_t k = 1; k < surface.run_size(r); ++k) uf.unite(surface.run_face(r, 0), surface.run_face(r, k));
  }
  // Components numbered by their smallest boundary face: the root, since roots are minimal, so
  // it is numbered before the other members.
  std::vector<u32> component(nb);
  std::vector<std::int64_t> chi;
  for (u32 i = 0; i < nb; ++i) {
    const u32 root = uf.find(i);
    if (root == i) {
      component[i] = static_cast<u32>(chi.size());
      chi.push_back(0);
    } else {
      component[i] = component[root];
    }
    chi[component[i]] += 1;  // F
  }
  for (std::size_t r = 0; r < surface.run_count(); ++r) chi[component[surface.run_face(r, 0)]] -= 1;  // E
  // V: each (vertex, component) of the boundary faces once.
  std::vector<std::uint64_t> at_vertex(4 * nb);
  tbb::parallel_for(std::size_t{0}, nb, [&](std::size_t i) {
    const auto q = topo.face_vertices(FaceId(surface.faces()[i]));
    for (int k = 0; k < 4; ++k) at_vertex[4 * i + k] = std::uint64_t{q[k].value} << 32 | component[i];
  });
  sort_unique(at_vertex);
  for (const std::uint64_t x : at_vertex) chi[static_cast<u32>(x)] += 1;
  return chi;
}

std::vector<std::uint8_t> boundary_star_flags(const HexMesh& mesh, const Topology& topo) {
  struct Scratch {
    VertexStar star;
    detail::UnionFind uf;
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

void add_boundary_checks(const HexMesh& /*mesh*/, const Topology& topo, const std::vector<std::uint8_t>& star_flags,
                         ValidationReport& report) {
  CheckResult edges = CheckResult::make("boundary_edge_not_in_two_faces", "edge",
                                        "A boundary edge lies in a number of boundary faces other than two.");
  CheckResult vertices =
      CheckResult::make("boundary_vertex_not_one_cycle", "vertex",
                        "The boundary faces around a boundary vertex form two or more cycles (a pinched vertex).");

  // An edge's boundary faces are counted once each, whatever its fan (boundary_surface.h).
  const BoundarySurface surface(topo);
  for (std::size_t r = 0; r < surface.run_count(); ++r) {
    if (surface.run_size(r) != 2) edges.add(surface.run_edge(r).value);
  }
  // Only the pinch is this check's business; an edge with other than two boundary faces is
  // reported by boundary_edge_not_in_two_faces.
  for (std::size_t v = 0; v < star_flags.size(); ++v) {
    if (star_flags[v] & kPinchedStar) vertices.add(v);
  }

  report.euler_boundary = boundary_euler_characteristics(topo, surface);
  report.checks.push_back(std::move(edges));
  report.checks.push_back(std::move(vertices));
}

}  // namespace hexproof::validators
