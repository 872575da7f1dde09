// Maximal chains of edges through "pass-through" vertices: the one routine behind singular
// curves (irregular edges through non-singular vertices), base-complex links (complex edges
// through non-corner vertices), the 2D links of a dual surface and chord skeleton polylines.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof::detail {

struct EdgeChain {
  bool closed = false;
  VertexId front, back;  // ends; on a closed chain both are its first vertex
};

struct EdgeChains {
  std::vector<EdgeChain> chains;
  Csr<EdgeId> edges;                         // per chain, in walking order front -> back
  Csr<VertexId> vertices;                    // per chain; edges + 1 on open chains, edges on closed ones
  std::vector<std::uint32_t> chain_of_edge;  // kNone for edges outside every chain

  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
};

// Chains over any graph: `vertex_count` vertices, `edge_count` edges, `ends(EdgeId)` giving an
// edge's two vertices (smaller id first). `members` lists the chain edges in increasing id
// order. A vertex with exactly two member edges passes a chain through unless `stop[v]` is
// set; every other vertex ends chains. Chains are numbered by their smallest edge. Open chains
// run from the end with the smaller vertex id; closed ones start at the smaller vertex of
// their smallest edge and leave it along that edge. An open chain whose two ends are one stop
// vertex (a loop through it) has no smaller end: like a closed one, it is walked so that its
// smallest edge goes from its smaller vertex to its larger one.
template <class Ends>
EdgeChains trace_chains(std::size_t vertex_count, std::size_t edge_count, Ends ends, std::span<const EdgeId> members,
                        std::span<const std::uint8_t> stop);

// The chains of mesh edges.
EdgeChains trace_edge_chains(const Topology& topo, std::span<const EdgeId> members, std::span<const std::uint8_t> stop);

template <class Ends>
EdgeChains trace_chains(std::size_t vertex_count, std::size_t edge_count, Ends ends, std::span<const EdgeId> members,
                        std::span<const std::uint8_t> stop) {
  const Csr<EdgeId> at_vertex = Csr<EdgeId>::build(vertex_count, [&](auto emit) {
    for (EdgeId e : members) {
      for (VertexId v : ends(e)) emit(v.value, e);
    }
  });
  auto passes = [&](VertexId v) { return !stop[v.value] && at_vertex[v.value].size() == 2; };
  auto other_end = [&](EdgeId e, VertexId v) {
    const std::array<VertexId, 2> ev = ends(e);
    return ev[0] == v ? ev[1] : ev[0];
  };
  auto next_edge = [&](VertexId v, EdgeId from) {
    const auto edges = at_vertex[v.value];
    return edges[0] == from ? edges[1] : edges[0];
  };

  EdgeChains out;
  out.chain_of_edge.assign(edge_count, EdgeChains::kNone);
  std::vector<EdgeId> forward, backward, chain;
  std::vector<VertexId> verts;
  for (EdgeId start : members) {
    if (out.chain_of_edge[start.value] != EdgeChains::kNone) continue;
    const auto id = static_cast<std::uint32_t>(out.chains.size());
    const std::array<VertexId, 2> start_ends = ends(start);
    // Follows the chain from v (reached through `start`) until a stop or back at `start`.
    // Sets `closed` when the walk comes back round to `start`.
    auto walk = [&](VertexId v, std::vector<EdgeId>& path, bool& closed) {
      path.clear();
      closed = false;
      EdgeId e = start;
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
    EdgeChain c;
    bool unused = false;
    VertexId last = walk(start_ends[1], forward, c.closed);
    VertexId first = start_ends[0];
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
    VertexId v = first;
    verts.push_back(v);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      out.chain_of_edge[chain[i].value] = id;
      v = other_end(chain[i], v);
      if (!(c.closed && i + 1 == chain.size())) verts.push_back(v);
    }
    c.front = verts.front();
    c.back = c.closed ? verts.front() : verts.back();
    for (EdgeId e : chain) out.edges.push_row_item(e);
    out.edges.close_row();
    for (VertexId x : verts) out.vertices.push_row_item(x);
    out.vertices.close_row();
    out.chains.push_back(c);
  }
  return out;
}

}  // namespace hexproof::detail
