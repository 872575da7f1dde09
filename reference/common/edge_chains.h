// Maximal chains of edges through "pass-through" vertices: the one routine behind singular
// curves (irregular edges through non-singular vertices) and base-complex links (complex
// edges through non-corner vertices).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/csr.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof {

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

// `members` lists the chain edges in increasing id order. A vertex with exactly two member
// edges passes a chain through unless `stop[v]` is set; every other vertex ends chains.
// Chains are numbered by their smallest edge. Open chains run from the end with the smaller
// vertex id; closed ones start at the smaller vertex of their smallest edge and leave it along
// that edge.
EdgeChains trace_edge_chains(const Topology& topo, std::span<const EdgeId> members, std::span<const std::uint8_t> stop);

}  // namespace hexproof
