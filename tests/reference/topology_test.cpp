#include "reference/topology/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "generators/grid.h"
#include "generators/relabel.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Reference cell tables: every face has 4 edges and every edge 2 faces, consistently.
TEST(ReferenceCell, EdgeFacesAndFaceEdgesAgree) {
  for (int e = 0; e < 12; ++e) {
    for (int side = 0; side < 2; ++side) {
      const int f = cell::kEdgeFaces[e][side];
      const auto& fe = cell::kFaceEdges[f];
      EXPECT_NE(std::find(fe.begin(), fe.end(), e), fe.end()) << "edge " << e << " face " << f;
    }
    // Exactly one of the two faces runs along the edge's direction (outward orientation).
    EXPECT_NE(cell::face_runs_along(cell::kEdgeFaces[e][0], e), cell::face_runs_along(cell::kEdgeFaces[e][1], e));
    // Edges of one direction group never lie on a face of the same axis.
    for (int side = 0; side < 2; ++side) EXPECT_NE(cell::face_axis(cell::kEdgeFaces[e][side]), cell::edge_axis(e));
  }
}

TEST(Topology, SingleHexCounts) {
  const HexMesh m = testing::single_hex();
  const Topology t = Topology::build(m);
  EXPECT_EQ(t.vertex_count(), 8u);
  EXPECT_EQ(t.face_count(), 6u);
  EXPECT_EQ(t.edge_count(), 12u);
  EXPECT_EQ(t.boundary_face_count(), 6u);
  EXPECT_TRUE(t.is_manifold());
  for (std::uint32_t e = 0; e < 12; ++e) {
    EXPECT_EQ(t.edge_valence(EdgeId(e)), 1u);
    EXPECT_TRUE(t.edge_on_boundary(EdgeId(e)));
    EXPECT_FALSE(t.edge_fan_closed(EdgeId(e)));
  }
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_TRUE(t.vertex_on_boundary(VertexId(v)));
}

// Faces and edges are numbered by their sorted vertex keys.
TEST(Topology, CanonicalNumberingIsLexicographic) {
  const HexMesh m = make_grid(2, 2, 2);
  const Topology t = Topology::build(m);
  for (std::uint32_t e = 1; e < t.edge_count(); ++e) {
    EXPECT_LT(t.edge_vertices(EdgeId(e - 1)), t.edge_vertices(EdgeId(e)));
  }
  auto sorted = [&](std::uint32_t f) {
    auto v = t.face_vertices(FaceId(f));
    std::sort(v.begin(), v.end());
    return v;
  };
  for (std::uint32_t f = 1; f < t.face_count(); ++f) EXPECT_LT(sorted(f - 1), sorted(f));
}

// Counts of an n^3 grid worked by hand: faces 3 n^2 (n+1), edges 3 n (n+1)^2.
TEST(Topology, GridCountsAndValences) {
  const std::uint32_t n = 3;
  const HexMesh m = make_grid(n, n, n);
  const Topology t = Topology::build(m);
  EXPECT_EQ(t.face_count(), 3u * n * n * (n + 1));
  EXPECT_EQ(t.edge_count(), 3u * n * (n + 1) * (n + 1));
  EXPECT_EQ(t.boundary_face_count(), 6u * n * n);
  EXPECT_TRUE(t.is_manifold());
  std::size_t interior = 0, boundary_v1 = 0, boundary_v2 = 0;
  for (std::uint32_t e = 0; e < t.edge_count(); ++e) {
    const EdgeId id(e);
    if (!t.edge_on_boundary(id)) {
      ++interior;
      EXPECT_EQ(t.edge_valence(id), 4u);
      EXPECT_TRUE(t.edge_fan_closed(id));
    } else if (t.edge_valence(id) == 1) {
      ++boundary_v1;
    } else {
      EXPECT_EQ(t.edge_valence(id), 2u);
      ++boundary_v2;
    }
  }
  EXPECT_EQ(boundary_v1, 12u * n);                  // the 12 box edges
  EXPECT_EQ(interior, 3u * n * (n - 1) * (n - 1));  // edges not on the boundary
  EXPECT_EQ(boundary_v2, t.edge_count() - interior - boundary_v1);
  // Vertex -> hex incidence: interior vertices have 8 hexes, box corners 1.
  EXPECT_EQ(t.vertex_hexes(VertexId(0)).size(), 1u);
  const std::uint32_t centre = 1 + (n + 1) * (1 + (n + 1) * 1);
  EXPECT_EQ(t.vertex_hexes(VertexId(centre)).size(), 8u);
  EXPECT_FALSE(t.vertex_on_boundary(VertexId(centre)));
}

// Walking the fan: consecutive slots share the face between them, and the fan of an interior
// grid edge turns counter-clockwise about its smaller->larger vertex direction.
TEST(Topology, FanSlotsShareFacesInOrder) {
  const HexMesh m = make_grid(3, 3, 3);
  const Topology t = Topology::build(m);
  for (EdgeId e : t.edges()) {
    const auto fan = t.edge_fan(e);
    for (std::size_t i = 0; i + 1 < fan.size(); ++i) {
      EXPECT_EQ(t.fan_face_after(fan[i]), t.fan_face_before(fan[i + 1])) << "edge " << e.value;
    }
    if (t.edge_fan_closed(e)) {
      EXPECT_EQ(t.fan_face_after(fan.back()), t.fan_face_before(fan.front()));
    } else {
      EXPECT_TRUE(t.face_on_boundary(t.fan_face_before(fan.front())));
      EXPECT_TRUE(t.face_on_boundary(t.fan_face_after(fan.back())));
    }
  }
  // Edge along +z through the grid centre column: vertices (1,1,1)-(1,1,2). Its 4 hexes in
  // counter-clockwise order seen from +z are (0,0),(1,0),(1,1),(0,1) in (i,j), up to rotation.
  const auto vid = [](int i, int j, int k) { return static_cast<std::uint32_t>(i + 4 * (j + 4 * k)); };
  EdgeId target;
  for (EdgeId e : t.edges()) {
    if (t.edge_vertices(e) == std::array{VertexId(vid(1, 1, 1)), VertexId(vid(1, 1, 2))}) target = e;
  }
  ASSERT_TRUE(target.valid());
  std::vector<std::uint32_t> order;
  for (FanSlot s : t.edge_fan(target)) order.push_back(s.hex().value % 9);  // (i + 3j) in layer
  ASSERT_EQ(order.size(), 4u);
  const std::vector<std::uint32_t> ccw = {0, 1, 4, 3};
  auto it = std::find(order.begin(), order.end(), ccw[0]);
  ASSERT_NE(it, order.end());
  std::rotate(order.begin(), it, order.end());
  EXPECT_EQ(order, ccw);
}

TEST(Topology, RingHasNoBoundaryOnlyInteriorFacesBetweenBlocks) {
  const HexMesh m = testing::hex_ring(5);
  const Topology t = Topology::build(m);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_EQ(t.face_count(), 5u * 6 - 5);  // each of 5 shared faces counted once
  EXPECT_EQ(t.boundary_face_count(), 5u * 4);
}

TEST(Topology, DoubletEdgeIsInteriorValenceTwo) {
  const HexMesh m = testing::doublet();
  const Topology t = Topology::build(m);
  EXPECT_TRUE(t.is_manifold());
  std::size_t interior = 0;
  for (EdgeId e : t.edges()) {
    if (!t.edge_on_boundary(e)) {
      ++interior;
      EXPECT_EQ(t.edge_valence(e), 2u);
      EXPECT_EQ(t.edge_vertices(e), (std::array{VertexId(2), VertexId(6)}));
    }
  }
  EXPECT_EQ(interior, 1u);
}

// Three hexes on one face: recorded, not treated as boundary or silently dropped.
TEST(Topology, FaceOnThreeHexesIsRecorded) {
  HexMesh m = testing::single_hex();
  for (int copy = 0; copy < 2; ++copy) {
    const std::uint32_t base = static_cast<std::uint32_t>(m.vertex_count());
    for (int i = 0; i < 4; ++i) m.add_vertex(i & 1, (i >> 1) & 1, -1.0 - copy);
    // Shares the bottom face {0,1,2,3} of the cube.
    m.add_hex({base + 0, base + 1, base + 3, base + 2, 0, 1, 2, 3});
  }
  const Topology t = Topology::build(m);
  ASSERT_EQ(t.overused_faces().size(), 1u);
  EXPECT_EQ(t.face_use_count(t.overused_faces()[0]), 3u);
  EXPECT_FALSE(t.face_on_boundary(t.overused_faces()[0]));
  EXPECT_FALSE(t.is_manifold());
  EXPECT_FALSE(t.non_manifold_edges().empty());
}

// Hex numbering and vertex numbering change nothing but ids.
TEST(Topology, RelabelledGridHasSameCounts) {
  HexMesh m = make_grid(3, 2, 2);
  const Topology a = Topology::build(m);
  HexMesh r = m;
  std::reverse(r.hex_vertices.begin(), r.hex_vertices.end());  // reverses hex order and flips each hex
  // Reversing each hex's 8 vertices (7..0) maps the cube to a mirrored numbering; counts remain.
  const Topology b = Topology::build(r);
  EXPECT_EQ(a.face_count(), b.face_count());
  EXPECT_EQ(a.edge_count(), b.edge_count());
  EXPECT_EQ(a.boundary_face_count(), b.boundary_face_count());
  EXPECT_TRUE(b.is_manifold());
}

TEST(Topology, DegenerateHexDoesNotCrash) {
  HexMesh m = testing::single_hex();
  m.hex_vertices[6] = m.hex_vertices[5];  // collapse corner 6 onto 5
  const Topology t = Topology::build(m);
  EXPECT_EQ(t.hex_count(), 1u);
  EXPECT_LE(t.edge_count(), 12u);
}

// edge_between finds every edge from its two ends in either order (a binary search over the
// sorted vertex pairs), and nothing for pairs that are no edge: diagonals, a vertex with itself.
TEST(Topology, EdgeBetweenFindsEveryEdgeAndOnlyEdges) {
  for (const HexMesh& m : {make_grid(3, 2, 2), relabel(make_grid(2, 3, 2), 5), testing::hex_ring(5)}) {
    const Topology t = Topology::build(m);
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (EdgeId e : t.edges()) {
      const auto ends = t.edge_vertices(e);
      EXPECT_EQ(t.edge_between(ends[0], ends[1]), e);
      EXPECT_EQ(t.edge_between(ends[1], ends[0]), e);
      edges.emplace(ends[0].value, ends[1].value);
    }
    for (HexId h : t.hexes()) {
      const auto v = t.hex_vertices(h);
      for (int i = 0; i < 8; ++i) {
        EXPECT_FALSE(t.edge_between(VertexId(v[i]), VertexId(v[i])).valid());
        for (int j = i + 1; j < 8; ++j) {
          const auto pair = std::minmax(v[i], v[j]);
          EXPECT_EQ(t.edge_between(VertexId(v[i]), VertexId(v[j])).valid(), edges.count(pair) == 1)
              << v[i] << "-" << v[j];
        }
      }
    }
  }
}

// Releasing the vertex-to-hex map keeps every count and every other incidence.
TEST(Topology, ReleasedVertexHexesKeepTheRest) {
  const HexMesh m = make_grid(3, 2, 2);
  const Topology full = Topology::build(m);
  Topology t = Topology::build(m);
  ASSERT_TRUE(t.has_vertex_hexes());
  EXPECT_EQ(t.vertex_hexes(VertexId(0)).size(), 1u);  // a corner of the grid
  t.release_vertex_hexes();
  EXPECT_FALSE(t.has_vertex_hexes());
  EXPECT_LT(t.memory_bytes(), full.memory_bytes());
  EXPECT_EQ(t.vertex_count(), full.vertex_count());
  EXPECT_EQ(t.edge_count(), full.edge_count());
  EXPECT_EQ(t.face_count(), full.face_count());
  for (VertexId v : t.vertices()) EXPECT_EQ(t.vertex_on_boundary(v), full.vertex_on_boundary(v));
  for (EdgeId e : t.edges()) EXPECT_EQ(t.edge_vertices(e), full.edge_vertices(e));
}

TEST(Topology, OutOfRangeVertexThrows) {
  HexMesh m = testing::single_hex();
  m.hex_vertices[3] = 99;
  EXPECT_THROW(Topology::build(m), std::exception);
}

}  // namespace
}  // namespace hexproof
