// Properties of dual surfaces and their chords (docs/properties.md, "Dual surfaces"). Each
// returns an empty string when it holds and a description of the first violation otherwise.
#pragma once

#include <string>

#include "reference/base_complex/base_complex.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/sheets/base_complex_sheets.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// One face per (component, direction) visit of the sheet, or the visit is listed as unordered.
std::string dual_faces_match_visits(const BaseComplexSheets& sheets, const DualSurface& dual);
// The sheet crosses itself once per 2-intersection and three times per 3-intersection.
std::string dual_crossings_match_intersections(const BaseComplexSheets& sheets, const DualSurface& dual);
// The dual surface has a boundary exactly when the sheet has a link on the mesh boundary.
std::string dual_boundary_matches_sheet(const Topology& topo, const BaseComplex& bc, const BaseComplexSheets& sheets,
                                        const DualSurface& dual);
// On a manifold surface, each piece has chi = 2 - 2g - b (orientable) or 2 - k - b, so
// chi <= 2 * pieces - b, with an even gap when orientable.
std::string dual_euler_consistent(const DualSurface& dual);
// Discrete Gauss-Bonnet for pure quad manifold surfaces: the sum over interior vertices of
// (4 - valence) plus over boundary vertices of (2 - valence) is 4 chi.
std::string quad_valences_match_euler(const PolygonSurface& surface);
// Every slot (2D component, direction) with links belongs to a chord, and every skeleton
// polyline belongs to a chord and has at least two points.
std::string chords_cover_quad_slots(const DualSurfaceAnalysis& a);

}  // namespace hexproof::properties
