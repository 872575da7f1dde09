// The star of every vertex (the hex corners at it) cut into face-connected pieces: two corners
// at v are in one piece when their hexes share a face through v, or are one hex. A manifold
// mesh has one piece per used vertex; a vertex where two parts of the mesh touch without a face
// between them (a pinch, or a point of an unstitched seam) has two or more. Read by find_seams
// (seams.h) and unglue (unglue.h); works on the HexMesh alone, before any Topology.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::detail {

struct StarPieces {
  // Per vertex, its hex corners as half-vertex ids 8 * hex + local corner, increasing.
  Csr<std::uint32_t> corners;
  // Parallel to corners.items: the corner's piece, 0.. numbered by each piece's smallest hex.
  std::vector<std::uint32_t> piece;
  // Per vertex, how many pieces its star has (0 for an unused vertex).
  std::vector<std::uint32_t> piece_count;
};

// Requires every hex vertex id to be below mesh.vertex_count() (the readers guarantee it);
// throws InvalidMeshError, as Topology::build does, naming the first hex that breaks it.
// Sorting one small buffer per vertex, reused: no allocation per vertex.
StarPieces star_pieces(const HexMesh& mesh);

// The local faces of the reference cell through local corner c (three of them); c in 0..7.
const std::array<std::uint8_t, 3>& faces_at_corner(int c);

// A face's four vertex ids in increasing order: equal keys are the same face. Requires hex <
// mesh.hex_count() and local_face in 0..5 (not checked: it runs once per face in the loops).
std::array<std::uint32_t, 4> face_key(const HexMesh& mesh, std::uint32_t hex, int local_face);

}  // namespace hexproof::detail
