// Dual constraints ([SJ08] §2.1 and 3.1.1): properties of the sheets and chords of
// the mesh itself that every valid hex mesh has. Each returns an empty string when it holds and
// a description of the first violation otherwise. docs/properties.md says why each must hold.
#pragma once

#include <string>

#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// Each hex lies on exactly three sheet slots, one per local axis: the slot of axis a is the
// sheet of the hex's four edges along a, the sheet lists the hex, and the slot counts of all
// sheets add up to 3 H (with the multiplicities a self-intersecting sheet records).
std::string every_hex_on_three_sheet_slots(const Topology& topo, const FineDual& dual);
// Each mesh edge lies on exactly one sheet, and the sheets' edge counts add up to E.
std::string sheet_edges_partition_mesh_edges(const Topology& topo, const FineDual& dual);
// Each face lies on exactly one chord: the chord slot of axis a of a hex is the chord of its
// two faces across a, and the chords' face counts (length + 1 open, length closed) add up to F.
std::string chord_faces_partition_faces(const Topology& topo, const FineDual& dual);
// Consecutive hexes of a chord share a face of that chord, a closed chord's last hex shares one
// with its first, and an open chord starts and ends on boundary faces.
std::string chords_walk_through_shared_faces(const Topology& topo, const FineDual& dual);
// No chord visits the same hex twice in a row (Mitchell's condition 3 in dual form: a face
// joins two distinct hexes).
std::string no_chord_visits_a_hex_twice_in_a_row(const FineDual& dual);
// Each sheet's dual surface is a compact surface: with b boundary loops and Euler
// characteristic chi, chi + b <= 2, chi + b is even when the sheet is orientable, and a ring is
// exactly an orientable sheet with chi 0 and two loops.
std::string sheet_surfaces_are_surfaces(const FineDual& dual);
// Mitchell's seven conditions, checked in primal form by the validator (validators/
// mitchell_checks.h): none of the error checks fails.
std::string mitchell_conditions_hold(const HexMesh& mesh, const Topology& topo);

}  // namespace hexproof::properties
