// Sheet extraction ([SJ08] §3.2.3): collapsing a sheet (a layer of hexes) by merging
// the two ends of each of its edges, removing its hexes. It undoes pillowing and dicing.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// Thrown, with the reason, when the collapse would degenerate the mesh.
class ExtractionRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Collapses the sheet (FineDual numbering) through the mesh edge a-b. Refuses when the sheet
// crosses itself, when two of its edges share a vertex, when a remaining hex would lose a
// corner, or when the result is not a manifold mesh (a face on three hexes, a split fan, two
// hexes on the same eight vertices). Merged vertices go to the middle of the collapsed edge.
HexMesh extract_sheet(const HexMesh& mesh, std::uint32_t a, std::uint32_t b);

}  // namespace hexproof::generators
