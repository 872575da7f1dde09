// The smallest mesh with an interior edge of valence 2: the tour's valence-2-edge stop and the
// validator's hand-worked test share it.
#pragma once

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// A square prism [0,2]^2 x [0,1] cut along its diagonal into two hexes, each a triangular prism
// with a fourth, flat corner at the diagonal's midpoint (1, 1). Vertices 0-4 are the bottom
// (0,0), (2,0), (2,2), (0,2), (1,1) and 5-9 the same points on top; each hex's bottom quad runs
// counter-clockwise seen from above. The vertical edge 4-9 lies in these two hexes only, which
// share the two halves of the diagonal face around it (a hex doublet); their top and bottom quads
// share two edges.
HexMesh make_diagonal_pair();

}  // namespace hexproof::generators
