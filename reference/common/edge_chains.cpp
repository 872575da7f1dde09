#include "reference/common/edge_chains.h"

#include <algorithm>

namespace hexproof {

EdgeChains trace_edge_chains(const Topology& topo, std::span<const EdgeId> members,
                             std::span<const std::uint8_t> stop) {
  const std::size_t nv = topo.vertex_count();
  const Csr<EdgeId> at_vertex = Csr<EdgeId>::build(nv, [&](auto emit) {
    for (EdgeId e : members) {
      for (VertexId v : topo.edge_vertices(e)) emit(v.value, e);
    }
  });
  auto passes = [&](VertexId v) { return !stop[v.value] && at_vertex[v.value].size() == 2; };
  auto other_end = [&](EdgeId e, VertexId v) {
    const auto ends = topo.edge_vertices(e);
    return ends[0] == v ? ends[1] : ends[0];
  };
  auto next_edge = [&](VertexId v, EdgeId from) {
    const auto edges = at_vertex[v.value];
    return edges[0] == from ? edges[1] : edges[0];
  };

  EdgeChains out;
  out.chain_of_edge.assign(topo.edge_count(), EdgeChains::kNone);
  std::vector<EdgeId> forward, backward, chain;
  std::vector<VertexId> verts;
  for (EdgeId start : members) {
    if (out.chain_of_edge[start.value] != EdgeChains::kNone) continue;
    const auto id = static_cast<std::uint32_t>(out.chains.size());
    const auto ends = topo.edge_vertices(start);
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
    VertexId last = walk(ends[1], forward, c.closed);
    VertexId first = ends[0];
    chain.clear();
    if (c.closed) {
      chain.push_back(start);
      chain.insert(chain.end(), forward.begin(), forward.end());
    } else {
      first = walk(ends[0], backward, unused);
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

}  // namespace hexproof
