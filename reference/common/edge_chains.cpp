#include "reference/common/edge_chains.h"

namespace hexproof::detail {

EdgeChains trace_edge_chains(const Topology& topo, std::span<const EdgeId> members,
                             std::span<const std::uint8_t> stop) {
  return trace_chains(
      topo.vertex_count(), topo.edge_count(), [&](EdgeId e) { return topo.edge_vertices(e); }, members, stop);
}

}  // namespace hexproof::detail
