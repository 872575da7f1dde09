// trace_chains: maximal chains through vertices of degree two, on a hand-made graph with an
// open path, a closed loop, a stop vertex and a vertex of degree three; trace_edge_chains on
// one hex.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "reference/common/edge_chains.h"
#include "reference/topology/topology.h"
#include "support/test_meshes.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

constexpr std::uint32_t kNone = EdgeChains::kNone;

struct Graph {
  std::size_t vertex_count = 0;
  std::vector<std::array<VertexId, 2>> ends;  // smaller id first
  std::vector<EdgeId> members;
  std::vector<std::uint8_t> stop;

  EdgeChains trace() const {
    return trace_chains(
        vertex_count, ends.size(), [&](EdgeId e) { return ends[e.value]; }, members, stop);
  }
};

std::vector<std::uint32_t> edge_row(const EdgeChains& c, std::size_t i) {
  std::vector<std::uint32_t> out;
  for (EdgeId e : c.edges[i]) out.push_back(e.value);
  return out;
}
std::vector<std::uint32_t> vertex_row(const EdgeChains& c, std::size_t i) {
  std::vector<std::uint32_t> out;
  for (VertexId v : c.vertices[i]) out.push_back(v.value);
  return out;
}

// Edges (ids in brackets):
//   open path      5 -[2]- 1 -[0]- 4 -[1]- 2           ends 2 and 5, smallest edge in the middle
//   closed loop    7 -[3]- 8 -[4]- 6 -[5]- 7           smallest edge 3 = {7, 8}
//   stop vertex    10 -[6]- 11 -[7]- 12                stop[11] set
//   degree three   13 -[8]- 14 -[11]- 17, 13 -[9]- 15, 13 -[10]- 16
//   non-member     [12] = {1, 9}: vertex 1 still has two member edges
Graph sample_graph() {
  Graph g;
  g.vertex_count = 18;
  const std::vector<std::array<std::uint32_t, 2>> ends{{1, 4},   {2, 4},   {1, 5},   {7, 8},   {6, 8},
                                                       {6, 7},   {10, 11}, {11, 12}, {13, 14}, {13, 15},
                                                       {13, 16}, {14, 17}, {1, 9}};
  for (const auto& e : ends) g.ends.push_back({VertexId(e[0]), VertexId(e[1])});
  for (std::uint32_t e = 0; e < 12; ++e) g.members.push_back(EdgeId(e));
  g.stop.assign(g.vertex_count, 0);
  g.stop[11] = 1;
  return g;
}

TEST(EdgeChains, NoMembers) {
  Graph g = sample_graph();
  g.members.clear();
  const EdgeChains c = g.trace();
  EXPECT_TRUE(c.chains.empty());
  EXPECT_EQ(c.edges.size(), 0u);
  EXPECT_EQ(c.vertices.size(), 0u);
  EXPECT_EQ(c.chain_of_edge, std::vector<std::uint32_t>(13, kNone));
}

TEST(EdgeChains, ChainsNumberedBySmallestEdge) {
  const EdgeChains c = sample_graph().trace();
  ASSERT_EQ(c.chains.size(), 7u);
  // Smallest edges 0 (path), 3 (loop), 6, 7 (either side of the stop), 8 (13-14-17), 9, 10.
  EXPECT_EQ(c.chain_of_edge, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 1, 2, 3, 4, 5, 6, 4, kNone}));
}

TEST(EdgeChains, OpenPathRunsFromItsSmallerEnd) {
  const EdgeChains c = sample_graph().trace();
  EXPECT_FALSE(c.chains[0].closed);
  EXPECT_EQ(c.chains[0].front, VertexId(2));
  EXPECT_EQ(c.chains[0].back, VertexId(5));
  EXPECT_EQ(edge_row(c, 0), (std::vector<std::uint32_t>{1, 0, 2}));
  EXPECT_EQ(vertex_row(c, 0), (std::vector<std::uint32_t>{2, 4, 1, 5}));
}

TEST(EdgeChains, ClosedLoopStartsAtSmallerVertexOfSmallestEdgeAlongIt) {
  // Not at the loop's smallest vertex 6: at 7, the smaller end of edge 3, leaving along edge 3.
  const EdgeChains c = sample_graph().trace();
  EXPECT_TRUE(c.chains[1].closed);
  EXPECT_EQ(c.chains[1].front, VertexId(7));
  EXPECT_EQ(c.chains[1].back, VertexId(7));
  EXPECT_EQ(edge_row(c, 1), (std::vector<std::uint32_t>{3, 4, 5}));
  EXPECT_EQ(vertex_row(c, 1), (std::vector<std::uint32_t>{7, 8, 6}));  // as many vertices as edges
}

TEST(EdgeChains, StopVertexEndsChains) {
  const EdgeChains c = sample_graph().trace();
  EXPECT_EQ(edge_row(c, 2), (std::vector<std::uint32_t>{6}));
  EXPECT_EQ(vertex_row(c, 2), (std::vector<std::uint32_t>{10, 11}));
  EXPECT_EQ(edge_row(c, 3), (std::vector<std::uint32_t>{7}));
  EXPECT_EQ(vertex_row(c, 3), (std::vector<std::uint32_t>{11, 12}));
  EXPECT_EQ(c.chains[3].front, VertexId(11));
  EXPECT_EQ(c.chains[3].back, VertexId(12));
}

TEST(EdgeChains, StopRemovedJoinsTheTwoChains) {
  Graph g = sample_graph();
  g.stop[11] = 0;
  const EdgeChains c = g.trace();
  ASSERT_EQ(c.chains.size(), 6u);
  EXPECT_EQ(edge_row(c, 2), (std::vector<std::uint32_t>{6, 7}));
  EXPECT_EQ(vertex_row(c, 2), (std::vector<std::uint32_t>{10, 11, 12}));
  EXPECT_EQ(c.chain_of_edge[7], 2u);
  EXPECT_EQ(c.chain_of_edge[8], 3u);  // the later chains move down by one
}

TEST(EdgeChains, VertexOfDegreeThreeEndsChains) {
  const EdgeChains c = sample_graph().trace();
  EXPECT_EQ(edge_row(c, 4), (std::vector<std::uint32_t>{8, 11}));
  EXPECT_EQ(vertex_row(c, 4), (std::vector<std::uint32_t>{13, 14, 17}));
  EXPECT_EQ(edge_row(c, 5), (std::vector<std::uint32_t>{9}));
  EXPECT_EQ(vertex_row(c, 5), (std::vector<std::uint32_t>{13, 15}));
  EXPECT_EQ(edge_row(c, 6), (std::vector<std::uint32_t>{10}));
  EXPECT_EQ(vertex_row(c, 6), (std::vector<std::uint32_t>{13, 16}));
  for (std::size_t k = 4; k < 7; ++k) {
    EXPECT_FALSE(c.chains[k].closed);
    EXPECT_EQ(c.chains[k].front, VertexId(13));
  }
}

TEST(EdgeChains, EveryEdgeOfOneHexIsItsOwnChain) {
  // Every corner of a hex has three edges: twelve one-edge chains, numbered as the edges.
  const HexMesh mesh = testing::single_hex();
  const Topology topo = Topology::build(mesh);
  std::vector<EdgeId> all;
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) all.push_back(EdgeId(e));
  const std::vector<std::uint8_t> stop(topo.vertex_count(), 0);
  const EdgeChains c = trace_edge_chains(topo, all, stop);
  ASSERT_EQ(c.chains.size(), 12u);
  for (std::uint32_t e = 0; e < 12; ++e) {
    EXPECT_EQ(c.chain_of_edge[e], e);
    const auto ev = topo.edge_vertices(EdgeId(e));
    EXPECT_EQ(c.chains[e].front, ev[0]);
    EXPECT_EQ(c.chains[e].back, ev[1]);
  }
}

TEST(EdgeChains, FourEdgesOfOneHexFaceMakeOneLoop) {
  // The four edges around one face of a hex: a closed chain of four edges.
  const HexMesh mesh = testing::single_hex();
  const Topology topo = Topology::build(mesh);
  const auto face = topo.face_edges(FaceId(0));
  std::vector<EdgeId> members(face.begin(), face.end());
  std::sort(members.begin(), members.end());
  const std::vector<std::uint8_t> stop(topo.vertex_count(), 0);
  const EdgeChains c = trace_edge_chains(topo, members, stop);
  ASSERT_EQ(c.chains.size(), 1u);
  EXPECT_TRUE(c.chains[0].closed);
  EXPECT_EQ(c.edges[0].size(), 4u);
  EXPECT_EQ(c.vertices[0].size(), 4u);
  EXPECT_EQ(c.edges[0][0], members[0]);
  EXPECT_EQ(c.chains[0].front, topo.edge_vertices(members[0])[0]);
}

TEST(EdgeChains, LoopThroughAStopVertexIsOpenWithBothEndsThere) {
  // Triangle 0-1-2 with vertex 1 a stop: one open chain of all three edges that leaves 1 and
  // comes back to it (a closed singular curve through one singular vertex).
  Graph g;
  g.vertex_count = 3;
  g.ends = {{VertexId(0), VertexId(1)}, {VertexId(1), VertexId(2)}, {VertexId(0), VertexId(2)}};
  g.members = {EdgeId(0), EdgeId(1), EdgeId(2)};
  g.stop = {0, 1, 0};
  const EdgeChains c = g.trace();
  ASSERT_EQ(c.chains.size(), 1u);
  EXPECT_FALSE(c.chains[0].closed);
  EXPECT_EQ(c.chains[0].front, VertexId(1));
  EXPECT_EQ(c.chains[0].back, VertexId(1));
  ASSERT_EQ(c.edges[0].size(), 3u);
  const auto v = vertex_row(c, 0);
  ASSERT_EQ(v.size(), 4u);  // open: one more vertex than edges, 1 at both ends
  EXPECT_EQ(v.front(), 1u);
  EXPECT_EQ(v.back(), 1u);
  EXPECT_EQ(c.chain_of_edge, (std::vector<std::uint32_t>{0, 0, 0}));
  // Direction: the smallest edge (0-1) is walked from 0 to 1, so the chain is 1-2-0-1.
  EXPECT_EQ(v, (std::vector<std::uint32_t>{1, 2, 0, 1}));
  EXPECT_EQ(c.edges[0][0], EdgeId(1));
  EXPECT_EQ(c.edges[0][2], EdgeId(0));
}

TEST(EdgeChains, LoopThroughAStopAtTheSmallestEdgesSmallerEndLeavesAlongIt) {
  // The same triangle with vertex 0 the stop: edge 0-1 is walked from 0 to 1 again, so here the
  // chain leaves the stop along its smallest edge: 0-1-2-0.
  Graph g;
  g.vertex_count = 3;
  g.ends = {{VertexId(0), VertexId(1)}, {VertexId(1), VertexId(2)}, {VertexId(0), VertexId(2)}};
  g.members = {EdgeId(0), EdgeId(1), EdgeId(2)};
  g.stop = {1, 0, 0};
  const EdgeChains c = g.trace();
  ASSERT_EQ(c.chains.size(), 1u);
  EXPECT_FALSE(c.chains[0].closed);
  EXPECT_EQ(vertex_row(c, 0), (std::vector<std::uint32_t>{0, 1, 2, 0}));
  EXPECT_EQ(c.edges[0][0], EdgeId(0));
}

}  // namespace
}  // namespace hexproof
