// The vertex-link tests of the combinatorial checks (link a sphere or a disk, face doublets)
// read straight from Topology, without gathering the star (vertex_star.h), for meshes where no
// hex repeats a vertex. Then every face at v appears at as many hex corners at v as it has
// half-faces, and every hex at v has v at one corner, so the star's counts are Topology's:
// the answers are VertexStar's (tests/validators/simple_star_test.cpp compares both).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "validators/vertex_star.h"

namespace hexproof::validators {

struct SimpleStarAnswer {
  bool link_ok = false;    // the link is a sphere (interior) or a disk (with boundary)
  bool has_doublet = false;  // two faces at v share both their edges at v
};

// Reused buffers of one worker.
class SimpleStar {
 public:
  // v must be used by at least one hex, and no hex of the mesh may repeat a vertex.
  SimpleStarAnswer test(const HexMesh& mesh, const Topology& topo, VertexId v);

 private:
  std::vector<std::uint32_t> edges_;                 // distinct edges at v (link vertices)
  std::vector<std::uint64_t> ends_;  // per face at v: its two edges at v, smaller << 32 | larger
  // The same pairs as indices into edges_ (truncated to a byte; read only when edges_ has at
  // most kLocalEdges entries, so then exact).
  std::vector<std::array<std::uint8_t, 2>> local_ends_;
  static constexpr std::uint32_t kLocalEdges = 16;
  bool has_doublet();  // two entries of ends_ equal
  SmallUnionFind uf_;
};

}  // namespace hexproof::validators
