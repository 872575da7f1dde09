// Medit .mesh ASCII writer.
#pragma once

#include <string>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::io {

// MeshVersionFormatted 2 (double precision), Dimension 3, Vertices and Hexahedra with
// reference 0, 1-based indices, shortest round-trip decimals, End. Fields are not written:
// Medit has no place for them. Throws UsageError as check_writable does.
std::string write_medit(const HexMesh& mesh);

}  // namespace hexproof::io
