// Maximal chains of edges through "pass-through" vertices: the one routine behind singular
// curves (irregular edges through non-singular vertices), base-complex links (complex edges
// through non-corner vertices), the 2D links of a dual surface and chord skeleton polylines.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof::detail {

// Written over the graph's id types: mesh vertices and edges by default, the vertices and edges
// of a polygon surface for the links of a dual surface's 2D base complex.
template <class Vertex = VertexId>
struct EdgeChainOf {
  bool closed = false;
  Vertex front, back;  // ends; on a closed chain both are its first vertex
};

template <class Vertex = VertexId, class Edge = EdgeId>
struct EdgeChainsOf {
  std::vector<EdgeChainOf<Vertex>> chains;
  Csr<Edge> edges;                           // per chain, in walking order front -> back
  Csr<Vertex> vertices;                      // per chain; edges + 1 on open chains, edges on closed ones
  std::vector<std::uint32_t> chain_of_edge;  // kNone for edges outside every chain
};

using EdgeChain = EdgeChainOf<>;
using EdgeChains = EdgeChainsOf<>;

// The vertex id type of a graph whose `ends(Edge)` gives an edge's two vertices.
template <class Ends, class Edge>
using EndVertex = typename std::invoke_result_t<Ends&, Edge>::value_type;

// Chains over any graph: `vertex_count` vertices, `edge_count` edges (of id type Edge),
// `ends(Edge)` giving an edge's two vertices (smaller id first). `members` lists the chain edges in increasing id
// order. A vertex with exactly two member edges passes a chain through unless `stop[v]` is
// set; every other vertex ends chains. Chains are numbered by their smallest edge. Open chains
// run from the end with the smaller vertex id; closed ones start at the smaller vertex of
// their smallest edge and leave it along that edge. An open chain whose two ends are one stop
// vertex (a loop through it) has no smaller end: like a closed one, it is walked so that its
// smallest edge goes from its smaller vertex to its larger one.
template <class Edge = EdgeId, class Ends>
EdgeChainsOf<EndVertex<Ends, Edge>, Edge> trace_chains(std::size_t vertex_count, std::size_t edge_count, Ends ends,
                                                       std::type_identity_t<std::span<const Edge>> members,
                                                       std::span<const std::uint8_t> stop);

// The chains of mesh edges.
EdgeChains trace_edge_chains(const Topology& topo, std::span<const EdgeId> members, std::span<const std::uint8_t> stop);

template <class Edge, class Ends>
EdgeChainsOf<EndVertex<Ends, Edge>, Edge> trace_chains(std::size_t vertex_count, std::size_t edge_count, Ends ends,
                                                       std::type_identity_t<std::span<const Edge>> members,
                                                       std::span<const std::uint8_t> stop) {
  using Vertex = EndVertex<Ends, Edge>;
  const Csr<Edge> at_vertex = Csr<Edge>::build(vertex_count, [&](auto emit) {
    for (Edge e : members) {
      for (Vertex v : ends(e)) emit(v.value, e);
    }
  });
  auto passes = [&](Vertex v) { return !stop[v.value] && at_vertex[v.value].size() == 2; };
  auto other_end = [&](Edge e, Vertex v) {
    const std::array<Vertex, 2> ev = ends(e);
    return ev[0] == v ? ev[1] : ev[0];
  };
  auto next_edge = [&](Vertex v, Edge from) {
    const auto edges = at_vertex[v.value];
    return edges[0] == from ? edges[1] : edges[0];
  };

  EdgeChainsOf<Vertex, Edge> out;
  out.chain_of_edge.assign(edge_count, kNone);
  std::vector<Edge> forward, backward, chain;
  std::vector<Vertex> verts;
  for (Edge start : members) {
    if (out.chain_of_edge[start.value] != kNone) continue;
    const auto id = static_cast<std::uint32_t>(out.chains.size());
    const std::array<Vertex, 2> start_ends = ends(start);
    // Follows the chain from v (reached through `start`) until a stop or back at `start`.
    // Sets `closed` when the walk comes back round to `start`.
    auto walk = [&](Vertex v, std::vector<Edge>& path, bool& closed) {
      path.clear();
      closed = false;
      Edge e = start;
      while (passes(v)) {
        e = next_edge(v, e);
        if (e == start) {
          closed = true;
          break;
        }
        path.push_back(e);
        v = other_end(e, v);
      }
      return v;
    };
    EdgeChainOf<Vertex> c;
    bool unused = false;
    Vertex last = walk(start_ends[1], forward, c.closed);
    Vertex first = start_ends[0];
    chain.clear();
    if (c.closed) {
      chain.push_back(start);
      chain.insert(chain.end(), forward.begin(), forward.end());
    } else {
      first = walk(start_ends[0], backward, unused);
      chain.assign(backward.rbegin(), backward.rend());
      chain.push_back(start);
      chain.insert(chain.end(), forward.begin(), forward.end());
      if (last < first) {
        std::reverse(chain.begin(), chain.end());
        std::swap(first, last);
      }
    }
    verts.clear();
    Vertex v = first;
    verts.push_back(v);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      out.chain_of_edge[chain[i].value] = id;
      v = other_end(chain[i], v);
      if (!(c.closed && i + 1 == chain.size())) verts.push_back(v);
    }
    c.front = verts.front();
    c.back = c.closed ? verts.front() : verts.back();
    for (Edge e : chain) out.edges.push_row_item(e);
    out.edges.close_row();
    for (Vertex x : verts) out.vertices.push_row_item(x);
    out.vertices.close_row();
    out.chains.push_back(c);
  }
  return out;
}

}  // namespace hexproof::detail
