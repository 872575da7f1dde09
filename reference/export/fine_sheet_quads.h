// The dual surface of one fine (FineDual) sheet as the explorer and the tour draw it: one quad
// per hex crossing, through the midpoints of the hex's 4 edges along the crossing axis.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof {

// Appends 12 coordinates per quad (4 corners in cyclic order) to `out`, in sheet_hexes order.
void append_fine_sheet_quads(const HexMesh& mesh, const FineDual& dual, std::uint32_t sheet, std::vector<double>& out);

}  // namespace hexproof
