#include "generators/perturb.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "generators/random.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/reference_cell.h"
#include "reference/topology/topology.h"

namespace hexproof::generators {
namespace {

double min_corner_determinant(const HexMesh& m, HexId h) {
  const auto v = m.hex(h);
  double smallest = 1e300;
  for (int c = 0; c < 8; ++c) {
    const Point3 o = m.point(VertexId(v[c]));
    Point3 e[3];
    for (int k = 0; k < 3; ++k) {
      const Point3 p = m.point(VertexId(v[cell::kCornerNeighbours[c][k]]));
      e[k] = {p.x - o.x, p.y - o.y, p.z - o.z};
    }
    const double det = e[0].x * (e[1].y * e[2].z - e[1].z * e[2].y) - e[0].y * (e[1].x * e[2].z - e[1].z * e[2].x) +
                       e[0].z * (e[1].x * e[2].y - e[1].y * e[2].x);
    smallest = std::min(smallest, det);
  }
  return smallest;
}

}  // namespace

HexMesh perturb(const HexMesh& mesh, double amplitude, std::uint64_t seed) {
  if (!(amplitude >= 0)) throw UsageError("perturb: amplitude must be non-negative");
  HexMesh out = mesh;
  const Topology topo = Topology::build(out);
  SplitMix64 rng(seed);
  for (std::uint32_t v = 0; v < out.vertex_count(); ++v) {
    // Shortest edge at v, over its hexes.
    double shortest = 1e300;
    for (std::uint32_t h : topo.vertex_hexes(VertexId(v))) {
      const auto hv = out.hex(HexId(h));
      for (const auto& e : cell::kEdgeVertices) {
        if (hv[e[0]] != v && hv[e[1]] != v) continue;
        const Point3 a = out.point(VertexId(hv[e[0]])), b = out.point(VertexId(hv[e[1]]));
        shortest = std::min(shortest, std::hypot(a.x - b.x, a.y - b.y, a.z - b.z));
      }
    }
    const double d[3] = {rng.unit() * 2 - 1, rng.unit() * 2 - 1, rng.unit() * 2 - 1};
    if (topo.vertex_hexes(VertexId(v)).empty() || shortest == 1e300) continue;
    const double* base = &mesh.coords[3 * v];
    double scale = amplitude * shortest / std::sqrt(3.0);
    for (int attempt = 0; attempt <= 8; ++attempt, scale /= 2) {
      for (int k = 0; k < 3; ++k) out.coords[3 * v + k] = base[k] + (attempt == 8 ? 0.0 : scale * d[k]);
      bool ok = true;
      for (std::uint32_t h : topo.vertex_hexes(VertexId(v))) ok = ok && min_corner_determinant(out, HexId(h)) > 0;
      if (ok || attempt == 8) break;
    }
  }
  return out;
}

HexMesh mirror(const HexMesh& mesh, int axis) {
  if (axis < 0 || axis > 2) throw UsageError("mirror: axis must be 0, 1 or 2");
  HexMesh out = mesh;
  for (std::size_t v = 0; v < out.vertex_count(); ++v) out.coords[3 * v + axis] = -out.coords[3 * v + axis];
  // Swapping corners across the local x axis (0<->1, 3<->2, 4<->5, 7<->6) reverses orientation.
  static constexpr int kSwap[8] = {1, 0, 3, 2, 5, 4, 7, 6};
  for (std::size_t h = 0; h < out.hex_count(); ++h) {
    for (int i = 0; i < 8; ++i) out.hex_vertices[8 * h + i] = mesh.hex_vertices[8 * h + kSwap[i]];
  }
  return out;
}

}  // namespace hexproof::generators
