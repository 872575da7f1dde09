// Is the boundary of the mesh a closed 2-manifold quad surface? And the Euler characteristic of
// each of its connected components. Definitions in docs/definitions.md.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "validators/boundary_surface.h"
#include "validators/validation_report.h"

namespace hexproof::validators {

// Appends boundary_edge_not_in_two_faces and boundary_vertex_not_one_cycle, and sets
// report.euler_boundary. `topo` must be Topology::build(mesh) (validate() checks it); any mesh,
// manifold or not, is accepted: defects become failed checks.
void add_boundary_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report);

// The shape of every boundary vertex's boundary star (vertex_star.h), found once for the
// boundary and Mitchell checks: per vertex, kPinchedStar when its boundary faces form two or more
// cycles (every degree 2), kStarNotOneCycle when they are not exactly one cycle; 0 for interior
// vertices and those whose star cannot be gathered (a hex repeating the vertex).
inline constexpr std::uint8_t kPinchedStar = 1, kStarNotOneCycle = 2;
std::vector<std::uint8_t> boundary_star_flags(const HexMesh& mesh, const Topology& topo);
// The same checks with `star_flags` = boundary_star_flags(mesh, topo).
void add_boundary_checks(const HexMesh& mesh, const Topology& topo, const std::vector<std::uint8_t>& star_flags,
                         ValidationReport& report);

// The boundary faces (faces used by one hex) split into components connected through shared
// edges; for each component, in order of its smallest face id, V - E + F counted over that
// component's own vertices, edges and faces (a vertex where two components touch counts once in
// each).
std::vector<std::int64_t> boundary_euler_characteristics(const Topology& topo);
// The same from the boundary gathered already (`surface` built from `topo`).
std::vector<std::int64_t> boundary_euler_characteristics(const Topology& topo, const BoundarySurface& surface);

}  // namespace hexproof::validators
