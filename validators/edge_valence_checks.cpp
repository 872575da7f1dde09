#include "validators/edge_valence_checks.h"

#include "validators/parallel_flags.h"

namespace hexproof::validators {

CheckResult interior_valence_2_check(const Topology& topo) {
  CheckResult c = CheckResult::make("interior_edge_of_valence_2", "edge",
                                    "An interior edge lies in exactly two hexes; at least three must meet at an interior edge.");
  const std::vector<std::uint8_t> flags = parallel_flags<NoScratch>(topo.edge_count(), [&](std::size_t e, NoScratch&) {
    const EdgeId id(static_cast<std::uint32_t>(e));
    return std::uint8_t{!topo.edge_on_boundary(id) && topo.edge_fan_closed(id) && topo.edge_valence(id) == 2};
  });
  for (std::size_t e = 0; e < flags.size(); ++e) {
    if (flags[e]) c.add(e);
  }
  return c;
}

void add_edge_valence_checks(const Topology& topo, ValidationReport& report) {
  report.checks.push_back(interior_valence_2_check(topo));
}

}  // namespace hexproof::validators
