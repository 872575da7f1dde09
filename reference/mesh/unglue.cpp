#include "reference/mesh/unglue.h"

#include <stdexcept>

#include "reference/mesh/star_pieces.h"

namespace hexproof {
using detail::StarPieces;
using detail::star_pieces;

UnglueReport unglue(HexMesh& mesh) {
  const StarPieces s = star_pieces(mesh);
  UnglueReport r;
  std::size_t extra = 0;
  for (std::uint32_t v = 0; v < s.piece_count.size(); ++v) {
    if (s.piece_count[v] >= 2) extra += s.piece_count[v] - 1;
  }
  const std::size_t old_count = mesh.vertex_count();
  if (old_count + extra > kMaxVertices) {
    throw std::length_error("unglue: splitting the seams would give " + std::to_string(old_count + extra) +
                            " vertices, more than 32-bit ids allow");
  }
  mesh.coords.reserve(3 * (old_count + extra));
  auto next = static_cast<std::uint32_t>(old_count);
  for (std::uint32_t v = 0; v < s.piece_count.size(); ++v) {
    const std::uint32_t pieces = s.piece_count[v];
    if (pieces < 2) continue;
    r.split.push_back(v);
    const std::uint32_t first = next;  // copy of piece p is first + p - 1
    for (std::uint32_t p = 1; p < pieces; ++p) {
      const Point3 q = mesh.point(VertexId(v));
      mesh.add_vertex(q.x, q.y, q.z);
      r.copies.push_row_item(next++);
    }
    r.copies.close_row();
    const auto row = s.corners[v];
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::uint32_t p = s.piece[s.corners.offsets[v] + i];
      if (p > 0) mesh.hex_vertices[row[i]] = first + p - 1;
    }
  }
  return r;
}

}  // namespace hexproof
