// Properties that keep blocks glued to themselves honest (docs/properties.md, "Base complex"):
// the base-complex sheets against an independent computation, and dual surfaces that lose no
// visit. Each returns an empty string when it holds and a description of the first violation.
#pragma once

#include <string>

#include "reference/base_complex/base_complex.h"
#include "reference/dual/fine_dual.h"
#include "reference/dual_surface/dual_surface.h"
#include "reference/sheets/base_complex_sheets.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// The base-complex sheets are the classes of links joined by shared fine dual sheets: two links
// are in one sheet exactly when a chain of links, each sharing a fine sheet (a layer of hexes)
// with the next through one of its edges, joins them. Computed from the fine dual alone, with
// no component, direction or patch.
std::string sheets_are_fine_sheet_link_classes(const BaseComplex& bc, const FineDual& fine,
                                               const BaseComplexSheets& sheets);

// Every (component, direction) visit of the sheet to a cube component, self-touching or not,
// or to a ring with 4 block edges, is a face (never left unordered), and every face has at
// least three corners. Only components that are no block (kind other, or a ring whose twist
// joins its loops or merges its directions) may be left.
std::string every_visit_is_a_face(const BaseComplex& bc, const DualSurface& dual);

}  // namespace hexproof::properties
