// Mitchell's seven conditions for an arrangement of sheets to be dual to a hex mesh ([SJ08],
// section 3.1.1), each stated and checked in primal form on the mesh itself. The dictionary is
// dual centroid <-> hex, chord segment <-> face, 2-cell <-> edge, 3-cell <-> vertex; each check's
// correspondence and the choices made where the text is ambiguous are in docs/definitions.md.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "validators/validation_report.h"

namespace hexproof::validators {

// Appends, in order: mitchell_1_edge_has_two_distinct_vertices,
// mitchell_2_every_vertex_in_a_hex (a warning), mitchell_3_interior_face_in_two_distinct_hexes,
// mitchell_4_boundary_star_is_one_disk, mitchell_5_face_has_four_distinct_edges,
// mitchell_6_hex_has_six_distinct_faces, mitchell_7_vertex_pair_has_one_edge_fan. `topo` must
// be Topology::build(mesh) (validate() checks it); any mesh is accepted.
void add_mitchell_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report);
// The same with `star_flags` = boundary_star_flags(mesh, topo) (boundary_checks.h), so that
// validate() finds each boundary star's shape once for both families. When no hex of the mesh
// repeats a vertex (`repeated_vertices` false, known from the combinatorial checks), conditions
// 1, 5 and 6 cannot fail and 3 fails exactly at the faces in three or more hexes (hexes with
// eight distinct vertices have distinct edges and faces, and are distinct from their
// neighbours), so those passes are skipped.
void add_mitchell_checks(const Topology& topo, const std::vector<std::uint8_t>& star_flags, ValidationReport& report,
                         bool repeated_vertices = true);

}  // namespace hexproof::validators
