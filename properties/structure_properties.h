// Properties of the structure analysis that hold for every analysable mesh. Each returns an
// empty string when it holds and a description of the first violation otherwise, so tests,
// the property suite and other tools can call them alike. docs/properties.md says why each
// must hold.
#pragma once

#include <string>

#include "reference/base_complex/base_complex.h"
#include "reference/dual/fine_dual.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// Every hex lies in exactly one component, and the component hex lists partition the hexes.
std::string components_partition_hexes(const Topology& topo, const BaseComplex& bc);
// Every complex face lies in exactly one patch; every boundary face is a complex face; each
// patch has the same two sides (two components, or one and the boundary) on all its faces.
std::string patches_have_consistent_sides(const Topology& topo, const BaseComplex& bc);
// When every component is a cube-like cell, every patch a disc and every link open,
// V_B - E_B + F_B - H_B equals V - E + F - H of the mesh. Holds vacuously otherwise.
std::string euler_identity_on_cell_complexes(const Topology& topo, const BaseComplex& bc);
// Whether the identity above applies (every component, patch and link is a cell).
bool base_complex_is_cell_complex(const Topology& topo, const BaseComplex& bc);
// Every singular curve's edges are irregular, chained, of one valence and one boundary status.
std::string singular_curves_are_uniform_chains(const Topology& topo, const SingularityGraph& sing);
// Each chord slot's chord lies on the sheets of the hex's two other axes, and chords never
// visit the same hex twice in a row.
std::string chords_lie_on_their_two_sheets(const Topology& topo, const FineDual& dual);
// Every sheet is closed or meets the boundary (no sheet ends inside the mesh): a sheet with no
// boundary edge has an empty boundary, a sheet with one has at least one boundary loop.
std::string sheets_closed_or_reach_boundary(const Topology& topo, const FineDual& dual);
// The main sheets cover every component that lies on some sheet, and none of them is
// removable (all its components covered by the other main sheets) in the paper profile.
std::string main_sheets_cover_and_are_irredundant(const BaseComplex& bc, const SheetDecomposition& d);
// M is symmetric with non-negative entries, and (paper profile) ||M||_F >= sqrt(n).
std::string matrix_symmetric_nonnegative(const SheetDecomposition& d);
// ||M_main - diag||_F <= ||M_all - diag||_F: the main matrix's off-diagonal part is a
// principal submatrix of the full one.
std::string main_off_diagonal_norm_bounded(const SheetDecomposition& d);

}  // namespace hexproof::properties
