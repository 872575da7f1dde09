// Geometric validity and quality of each hex: corner Jacobian determinants, the Verdict-style
// scaled Jacobian, and the exact sign of every corner tetrahedron (CGAL's exact orientation
// predicate, so "inverted" is never a rounding artefact). Definitions in docs/definitions.md,
// section "Geometric quality". CGAL is included only by geometric_checks.cpp.
#pragma once

#include <array>
#include <cmath>
#include <span>

#include "reference/mesh/hex_mesh.h"
#include "validators/validation_report.h"

namespace hexproof::validators {

// What the geometric checks compute for one hex with corner points p (reference_cell.h order).
struct HexGeometry {
  // det(p[n0] - p[c], p[n1] - p[c], p[n2] - p[c]) for corner c with neighbours
  // cell::kCornerNeighbours[c], in floating point. Positive on an untangled hex.
  std::array<double, 8> corner_jacobian{};
  // Exact sign (-1, 0, +1) of the same determinant, decided by CGAL::orientation.
  std::array<int, 8> corner_sign{};
  // Minimum over the 8 corners and the centre of the determinant of unit-length edge (or
  // principal axis) vectors; the sign of a corner's term is the exact sign. See definitions.md.
  double scaled_jacobian = 0;

  // Defined here so that the per-hex statistics inline them.
  bool inverted() const {  // some corner tetrahedron is negatively oriented (exactly)
    bool any = false;
    for (int s : corner_sign) any |= s < 0;
    return any;
  }
  bool degenerate() const {  // none negative, some exactly flat
    bool any = false;
    for (int s : corner_sign) any |= s == 0;
    return !inverted() && any;
  }
  // The corner Jacobian with its sign replaced by the exact one (0 when exactly flat). This is
  // the value the statistics and the untangling objective use.
  double signed_corner_jacobian(int corner) const {
    return corner_sign[corner] == 0 ? 0.0 : corner_sign[corner] * std::abs(corner_jacobian[corner]);
  }
};

// The geometry of one hex. The points must be finite (add_geometric_checks reports hexes with a
// non-finite corner as non_finite_coordinate and never passes them here); never throws.
HexGeometry hex_geometry(const std::array<Point3, 8>& p);
// The 8 corner points of hex h. Requires h < mesh.hex_count() and the hex's vertex ids in range
// (as Topology::build checks); not checked, since it runs once per hex in the geometric loop.
std::array<Point3, 8> hex_points(const HexMesh& mesh, HexId h);

// Bin edges of the scaled Jacobian histogram: bins are [e_i, e_{i+1}) except the last, which is
// closed; values below -1 count in the first bin and above 1 in the last.
std::span<const double> scaled_jacobian_bin_edges();

// Appends non_finite_coordinate, inverted_hex and degenerate_hex and fills report.quality.
// Requires the hexes' vertex ids in range (Topology::build checks them first in validate()).
void add_geometric_checks(const HexMesh& mesh, ValidationReport& report);

}  // namespace hexproof::validators
