// Tet-split hex meshes ([Xu18] Fig. 16(d)): a closed surface tetrahedralized by the TetGen
// library, each tet split into 4 hexes (generators/tets_to_hexes.h).
#pragma once

#include <string>

#include "generators/surfaces.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

struct TetgenOptions {
  double max_radius_edge = 1.414;  // TetGen -q: quality bound (0: no quality refinement)
  double max_volume = 0;           // TetGen -a: volume bound (0: none)
};

// The largest volume one connected piece of a closed triangle surface encloses (each piece
// consistently oriented, inward or outward).
double largest_enclosed_volume(const TriangleSurface& surface);

// Tetrahedralizes the closed surface and splits every tet into 4 hexes. Throws InputError with
// TetGen's complaint when it fails (e.g. an open or self-intersecting surface) or produces no
// tetrahedron, and UsageError before TetGen runs when the volume bound asks for more tets than
// kMaxHexes / 4 or the radius-edge bound is below 1 (where TetGen may never stop); the split itself throws as
// split_tets does.
HexMesh tetsplit(const TriangleSurface& surface, const TetgenOptions& options = {});

}  // namespace hexproof::generators
