// The vertex-link tests of the combinatorial checks (link a sphere or a disk, face doublets)
// read straight from Topology, without gathering the star (vertex_star.h), for meshes where no
// hex repeats a vertex. Then every face at v appears at as many hex corners at v as it has
// half-faces, and every hex at v has v at one corner, so the star's counts are Topology's:
// the answers are VertexStar's (tests/validators/simple_star_test.cpp compares both).
//
// Interior vertices of a manifold topology (no face in three hexes, every edge fan one chain or
// cycle) need less still (`test_interior`): every face at v is in exactly two hexes at v, so the
// link has 3F/2 edges for F hexes; its vertices are the mesh edges at v, one per neighbour
// vertex (an edge is its vertex pair); since each link vertex's triangles form one fan, the
// triangles are connected through shared link edges exactly when they are through shared link
// vertices; and two faces at v sharing both their edges at v show up as one neighbour pair seen
// at four hex corners instead of two. So the hexes' own vertex rows answer everything.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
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
  // v must be used by at least one hex, and no hex of the mesh may repeat a vertex. Takes
  // test_interior's path when it applies, test_general's otherwise.
  SimpleStarAnswer test(const HexMesh& mesh, const Topology& topo, VertexId v);
  // Any such vertex: reads the hexes' edges and faces and the faces' half-faces.
  SimpleStarAnswer test_general(const HexMesh& mesh, const Topology& topo, VertexId v);
  // Also requires topo.is_manifold() and v not on the boundary: reads the hexes' vertex rows.
  // Takes test_small_interior's answer when it has one, test_interior_any_size's otherwise.
  SimpleStarAnswer test_interior(const HexMesh& mesh, const Topology& topo, VertexId v);
  SimpleStarAnswer test_interior_any_size(const HexMesh& mesh, const Topology& topo, VertexId v);
  // The same answer in fixed arrays, or none when the link has more than kLocalEdges vertices.
  std::optional<SimpleStarAnswer> test_small_interior(const HexMesh& mesh, const Topology& topo, VertexId v);

 private:
  std::vector<std::uint32_t> edges_;                 // distinct edges at v (link vertices)
  std::vector<std::uint64_t> ends_;  // per face at v: its two edges at v, smaller << 32 | larger
  // The same pairs as indices into edges_ (truncated to a byte; read only when edges_ has at
  // most kLocalEdges entries, so then exact).
  std::vector<std::array<std::uint8_t, 2>> local_ends_;
  static constexpr std::uint32_t kLocalEdges = 16;
  bool has_doublet();  // two entries of ends_ equal
  detail::UnionFind uf_;
  // test_interior: per hex at v, its three neighbour vertices as indices into edges_ (which then
  // holds neighbour vertex ids).
  std::vector<std::array<std::uint32_t, 3>> corners_;
  std::vector<std::uint64_t> pieces_;
  bool connected_link();               // the triangles of corners_ form one piece
  std::size_t distinct_face_pairs();  // distinct neighbour pairs of the corners' faces
};

}  // namespace hexproof::validators
