// Splitting tetrahedra into hexahedra: each tet becomes 4 hexes, one per corner, made of the
// corner, the three edge midpoints, the three face centroids and the tet centroid around it.
// Neighbouring tets share their midpoints and centroids, so the result is conforming.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// `points` holds 3 coordinates per point, `tets` 4 point ids per tet. Negatively oriented tets
// are flipped first so every hex comes out positively oriented. Throws InputError
// on an out-of-range id or a tet with a repeated vertex.
HexMesh split_tets(const std::vector<double>& points, const std::vector<std::uint32_t>& tets);

}  // namespace hexproof::generators
