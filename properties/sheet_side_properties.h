// Side patches of base-complex sheets recounted from the patches' links, and their shape in a
// cube component, where they are known without any sheet code: the two faces of the block
// perpendicular to the sheet's links. A fault in the side-patch rule keeps every relation and
// matrix property self-consistent (they read the same lists), so only a recount sees it.
#pragma once

#include <string>

#include "reference/base_complex/base_complex.h"
#include "reference/sheets/sheet_decomposition.h"

namespace hexproof::properties {

// Every sheet's side patches (the paper's rule, and the profile's list in the paper profile)
// are the patches of its components that hold none of its links, recounted from the base
// complex's patch links.
std::string side_patches_recounted(const BaseComplex& bc, const SheetDecomposition& d);

// In a cube component (not touching itself), for each direction: exactly two of its patches
// hold none of the direction's links, they share no link (opposite faces), and a sheet visiting
// the component once has exactly those two there as sides. Two sheets crossing there share no
// side in it, and in the paper profile a pair with no common side has p = 0.
std::string cube_sheet_sides_are_parallel_pairs(const BaseComplex& bc, const SheetDecomposition& d);

}  // namespace hexproof::properties
