// `--unglue`: opens unstitched seams (seams.h) by giving each face-connected piece of a vertex's
// star its own copy of the vertex. A slit whose mouth was left glued opens into a notch; two
// blocks meeting along an edge come apart. Faces and hexes are unchanged, so a face shared by two
// hexes stays shared; only vertices (and with them edges) that no face holds together are split.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof {

struct UnglueReport {
  // Original ids of the vertices that were split, increasing.
  std::vector<std::uint32_t> split;
  // Per split vertex, the ids of its new copies (pieces 1, 2, ... of its star; piece 0, the one
  // holding its smallest hex, keeps the original id). New ids follow the mesh's old vertices in
  // order of original id, then piece.
  detail::Csr<std::uint32_t> copies;

  std::size_t new_vertices() const { return copies.total(); }
};

// Splits `mesh` in place and says what it split. Copies take the original's coordinates.
// Feature tags keep naming the original id (piece 0). Same precondition as star_pieces; throws
// std::length_error when the copies would exceed kMaxVertices.
UnglueReport unglue(HexMesh& mesh);

}  // namespace hexproof
