// Unstitched seams: places where two parts of a mesh touch along edges or at vertices without
// a face between them (a zero-width slit whose mouth was left glued, two blocks meeting along an
// edge). The cell complex is then not a manifold and the structure cannot be analysed; this
// finds the elements and says so in words a user can act on (`--unglue`, unglue.h, splits them).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof {

struct SeamReport {
  // Vertices whose hexes form two or more face-connected fans, increasing, with their fan counts.
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> vertex_fans;
  // Edges (smaller end first, increasing) whose hexes form two or more fans around the edge:
  // hexes that meet only along the edge.
  std::vector<std::array<std::uint32_t, 2>> edges;

  bool empty() const { return vertices.empty() && edges.empty(); }
  std::uint32_t max_fans() const;
};

// Same precondition as star_pieces (star_pieces.h).
SeamReport find_seams(const HexMesh& mesh);

// One sentence, e.g. "8 edges where hexes meet only along the edge (3-7, ...); 9 vertices whose
// hexes form 2 separate fans (3, ...); re-run with --unglue to split them", naming at most
// `max_examples` elements of each kind. Empty when the report is.
std::string describe_seams(const SeamReport& seams, std::size_t max_examples = 10);

}  // namespace hexproof
