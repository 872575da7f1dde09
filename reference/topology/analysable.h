// The precondition of every analysis stage (singularities, base complex, sheets): a manifold
// mesh without degenerate hexes. `hexproof validate` explains failures in detail; analysis
// stages refuse with one clear sentence.
#pragma once

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof {

// Throws InvalidMeshError naming the first problem: a hex with a repeated vertex, a face used
// by more than two hexes, or an edge whose hexes do not form a single fan (named with the
// other elements of the unstitched seam, seams.h, when hexes meet only along edges).
void require_analysable(const HexMesh& mesh, const Topology& topo);

}  // namespace hexproof
