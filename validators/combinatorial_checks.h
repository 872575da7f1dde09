// Combinatorial validity of a hex mesh: repeated vertices, overused faces, doublets, vertex
// links, orientation of neighbouring hexes, unreferenced vertices, and the Euler characteristic
// of the volume. Definitions in docs/definitions.md, section "Validity checks".
#pragma once

#include <cstdint>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "validators/validation_report.h"

namespace hexproof::validators {

// Appends, in this order: hex_repeated_vertex, face_shared_by_more_than_two_hexes, hex_doublet,
// interior_face_doublet, boundary_face_doublet, vertex_link_not_sphere_or_disk,
// inconsistent_orientation, unreferenced_vertex (a warning). Sets report.euler_volume.
void add_combinatorial_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report);

// V - E + F - H where V counts only vertices used by at least one hex (a stray point is not part
// of the cell complex), E and F are Topology's edges and faces.
std::int64_t volume_euler_characteristic(const Topology& topo);

}  // namespace hexproof::validators
