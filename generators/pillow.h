// Pillowing ([SJ08] §3.2.1.1): a new sheet wrapped around a shrink set of hexes. The
// quads separating the shrink set from the rest (and, optionally, from the outside) are
// pushed apart: the shrink set gets inner copies of their vertices, and one new hex fills the
// gap behind each such quad. Pillowing the whole mesh is the padding layer of polycube and
// octree methods.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

struct PillowOptions {
  // Also pillow the shrink set's quads on the mesh boundary (always true for padding).
  bool boundary_quads = true;
  // How far inner copies move towards the centroid of their shrink-set hexes (0..1).
  double inset = 0.25;
  // Laplacian passes over the inner copies afterwards (those not on the mesh boundary), each
  // move kept only if no hex at the vertex gets a non-positive scaled Jacobian (smooth.h).
  int smooth_passes = 0;
};

// `shrink` flags the hexes of the shrink set (size = hex count). The result keeps the old hexes
// in order (shrink-set ones re-pointed at the inner copies) and appends one hex per pillowed
// quad, in face order; inner copies are appended after the old vertices. Throws
// UsageError on a size mismatch, InputError for a mesh that is not manifold. When `inner_copy_of`
// is given it receives, for each old vertex, the id of its inner copy (0xFFFFFFFF for none).
HexMesh pillow(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink, const PillowOptions& options = {},
               std::vector<std::uint32_t>* inner_copy_of = nullptr);

// The quads pillow(mesh, shrink, options) would pillow: one new hex each.
std::size_t pillowed_quad_count(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink, bool boundary_quads);

// Pillow of the whole mesh: one padding layer under the boundary.
HexMesh pad(const HexMesh& mesh, double inset = 0.25);

}  // namespace hexproof::generators
