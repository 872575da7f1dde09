#include "tour/highlight_helpers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "reference/mesh/errors.h"
#include "reference/mesh/reference_cell.h"

namespace hexproof::tour {

std::uint32_t sheet_through_hex(const Analysis& an, std::uint32_t hex, int axis) {
  const BaseComplex& bc = an.base_complex();
  const HexId h(hex);
  return an.sheets().sheets().sheet_of(bc.component_of_hex(h), bc.hex_direction(h, axis)).value;
}

namespace {

// A hex at mesh edge a-b and the local axis of that edge in it.
std::pair<std::uint32_t, int> hex_slot_of_edge(const Analysis& an, std::uint32_t a, std::uint32_t b) {
  const HexMesh& m = an.mesh();
  for (std::uint32_t h : an.topology().vertex_hexes(VertexId(a))) {
    for (int e = 0; e < cell::kEdges; ++e) {
      const std::uint32_t p = m.hex_vertices[8 * h + cell::kEdgeVertices[e][0]];
      const std::uint32_t q = m.hex_vertices[8 * h + cell::kEdgeVertices[e][1]];
      if ((p == a && q == b) || (p == b && q == a)) return {h, cell::edge_axis(e)};
    }
  }
  throw UsageError("tour: vertices " + std::to_string(a) + " and " + std::to_string(b) +
                   " are not joined by a hex edge");
}

}  // namespace

std::uint32_t sheet_along_edge(const Analysis& an, std::uint32_t a, std::uint32_t b) {
  const auto [h, axis] = hex_slot_of_edge(an, a, b);
  return sheet_through_hex(an, h, axis);
}

std::uint32_t fine_sheet_along_edge(const Analysis& an, std::uint32_t a, std::uint32_t b) {
  const auto [h, axis] = hex_slot_of_edge(an, a, b);
  return an.fine_dual().sheet_of_slot(HexId(h), axis);
}

std::uint32_t vertex_at(const HexMesh& mesh, double x, double y, double z) {
  for (VertexId v : mesh.vertices()) {
    const Point3 p = mesh.point(v);
    if (std::abs(p.x - x) < 1e-9 && std::abs(p.y - y) < 1e-9 && std::abs(p.z - z) < 1e-9) return v.value;
  }
  throw UsageError("tour: no vertex at the asked position");
}

std::vector<std::uint32_t> sorted_unique(std::vector<std::uint32_t> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace hexproof::tour
