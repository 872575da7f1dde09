// Properties of Topology that hold for every mesh (valid or not) and, where stated, for every
// manifold mesh. Each returns an empty string when it holds and a description of the first
// violation otherwise, so that tests, `hexproof` and other tools can call them alike.
#pragma once

#include <string>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// Each hex face maps to a face whose half-face list contains it, and back.
std::string halffaces_round_trip(const HexMesh& mesh, const Topology& topo);
// Each hex edge maps to an edge whose fan contains it, and the fan's faces chain: slot i's
// `after` face is slot i+1's `before` face (cyclically on closed fans).
std::string fans_chain(const HexMesh& mesh, const Topology& topo);
// Boundary faces form a surface in which every edge has exactly two boundary faces
// (manifold meshes whose boundary is a closed surface).
std::string boundary_edges_have_two_boundary_faces(const Topology& topo);
// Counting identity: 6 H = 2 F_interior + F_boundary; 12 H = sum of edge valences.
std::string incidence_counts_add_up(const Topology& topo);

}  // namespace hexproof::properties
