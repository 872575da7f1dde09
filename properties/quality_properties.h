// The scaled Jacobian recomputed per hex by a second, plain route: each corner's three edge
// vectors are found from the reference cube's coordinates (the neighbour one step along x, y
// and z), not from the validators' corner-neighbour table, so a corner left out of the minimum
// or a wrong neighbour shows on any hex whose worst corner it is.
#pragma once

#include <array>
#include <string>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::properties {

// The determinants of the unit Jacobian columns at the 8 corners (terms 0..7) and at the centre
// (term 8), with the sign of the floating-point determinant (docs/definitions.md, "Geometric
// quality"); the scaled Jacobian is their minimum.
std::array<double, 9> scaled_jacobian_terms(const std::array<Point3, 8>& p);
double scaled_jacobian_recomputed_for(const std::array<Point3, 8>& p);

// Every hex's scaled Jacobian (validators/geometric_checks.h) equals the recomputed one within
// `tolerance`. Hexes with a corner determinant within 1e-12 of zero are skipped: only there can
// the two routes' signs, exact and floating point, differ.
std::string scaled_jacobian_recomputed(const HexMesh& mesh, double tolerance = 1e-9);

}  // namespace hexproof::properties
