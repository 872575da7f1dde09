#include "generators/smooth.h"

#include <algorithm>
#include <vector>

#include "reference/mesh/reference_cell.h"
#include "validators/geometric_checks.h"

using namespace hexproof::validators;

namespace hexproof::generators {

double min_scaled_jacobian_at(const HexMesh& mesh, const Topology& topo, std::uint32_t v) {
  double smallest = 1e300;
  for (std::uint32_t h : topo.vertex_hexes(VertexId(v))) {
    smallest = std::min(smallest, hex_geometry(hex_points(mesh, HexId(h))).scaled_jacobian);
  }
  return smallest;
}

std::size_t smooth_vertices(HexMesh& mesh, const Topology& topo, std::span<const std::uint32_t> vertices, int passes,
                            SmoothRule rule) {
  std::size_t kept = 0;
  std::vector<std::uint32_t> neighbours;  // reused for every vertex
  for (int pass = 0; pass < passes; ++pass) {
    for (std::uint32_t v : vertices) {
      neighbours.clear();
      for (std::uint32_t h : topo.vertex_hexes(VertexId(v))) {
        const auto hv = mesh.hex(HexId(h));
        for (int c = 0; c < 8; ++c) {
          if (hv[c] != v) continue;
          for (auto n : cell::kCornerNeighbours[c]) neighbours.push_back(hv[n]);
        }
      }
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      if (neighbours.empty()) continue;
      double target[3] = {0, 0, 0};
      for (std::uint32_t n : neighbours) {
        for (int k = 0; k < 3; ++k) target[k] += mesh.coords[3 * std::size_t{n} + k];
      }
      const double before = rule == SmoothRule::kNoWorse ? min_scaled_jacobian_at(mesh, topo, v) : 0.0;
      double old[3];
      for (int k = 0; k < 3; ++k) {
        old[k] = mesh.coords[3 * std::size_t{v} + k];
        mesh.coords[3 * std::size_t{v} + k] = target[k] / static_cast<double>(neighbours.size());
      }
      const double after = min_scaled_jacobian_at(mesh, topo, v);
      if (after > 0 && after >= before) {
        ++kept;
      } else {
        for (int k = 0; k < 3; ++k) mesh.coords[3 * std::size_t{v} + k] = old[k];
      }
    }
  }
  return kept;
}

}  // namespace hexproof::generators
