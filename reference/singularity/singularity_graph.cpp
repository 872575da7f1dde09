#include "reference/singularity/singularity_graph.h"

#include <algorithm>

#include "reference/common/edge_chains.h"
#include "reference/common/manifold_precondition.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {
using u32 = std::uint32_t;
}

bool is_irregular_edge(const Topology& topo, EdgeId e) {
  return topo.edge_valence(e) != (topo.edge_on_boundary(e) ? 2u : 4u);
}

SingularityGraph SingularityGraph::build(const Topology& topo) {
  require_manifold_topology(topo, "the singularity graph");
  SingularityGraph g;
  const std::size_t nv = topo.vertex_count();
  g.vertex_singular_.assign(nv, 0);
  for (EdgeId e : topo.edges()) {
    if (is_irregular_edge(topo, e)) g.irregular_edges_.push_back(e);
  }
  // Vertex -> irregular edges, in increasing edge order.
  const Csr<EdgeId> at_vertex = Csr<EdgeId>::build(nv, [&](auto emit) {
    for (EdgeId e : g.irregular_edges_) {
      for (VertexId v : topo.edge_vertices(e)) emit(v.value, e);
    }
  });
  auto same_kind = [&](EdgeId a, EdgeId b) {
    return topo.edge_valence(a) == topo.edge_valence(b) && topo.edge_on_boundary(a) == topo.edge_on_boundary(b);
  };
  for (EdgeId e : g.irregular_edges_) {
    const auto ends = topo.edge_vertices(e);
    const bool b0 = topo.vertex_on_boundary(ends[0]), b1 = topo.vertex_on_boundary(ends[1]);
    if (b0 != b1) g.vertex_singular_[(b0 ? ends[0] : ends[1]).value] = 1;  // rule (a)
  }
  for (VertexId v : topo.vertices()) {
    const auto edges = at_vertex[v.value];
    if (edges.empty()) continue;
    if (edges.size() != 2) {
      g.vertex_singular_[v.value] = 1;  // rule (b)
    } else if (!same_kind(edges[0], edges[1])) {
      g.vertex_singular_[v.value] = 1;  // rule (c)
      g.kind_change_vertices_.push_back(v);
    }
  }
  for (VertexId v : topo.vertices()) {
    if (g.vertex_singular_[v.value]) g.singular_vertices_.push_back(v);
  }

  // Curves: chains of irregular edges through non-singular vertices.
  EdgeChains chains = trace_edge_chains(topo, g.irregular_edges_, g.vertex_singular_);
  for (std::size_t c = 0; c < chains.chains.size(); ++c) {
    const EdgeId first = chains.edges[c][0];
    SingularCurve curve;
    curve.closed = chains.chains[c].closed;
    curve.front = chains.chains[c].front;
    curve.back = chains.chains[c].back;
    curve.valence = topo.edge_valence(first);
    curve.on_boundary = topo.edge_on_boundary(first);
    g.curves_.push_back(curve);
  }
  g.curve_of_edge_ = SparseIdMap::from_dense(chains.chain_of_edge);
  g.curve_edges_ = std::move(chains.edges);
  g.curve_vertices_ = std::move(chains.vertices);
  return g;
}

}  // namespace hexproof
