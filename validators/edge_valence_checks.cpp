#include "validators/edge_valence_checks.h"

namespace hexproof::validators {

CheckResult interior_valence_2_check(const Topology& topo) {
  CheckResult c = CheckResult::make("interior_edge_of_valence_2", "edge",
                                    "An interior edge lies in exactly two hexes; at least three must meet at an interior edge.");
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    const EdgeId id(e);
    if (!topo.edge_on_boundary(id) && topo.edge_fan_closed(id) && topo.edge_fan(id).size() == 2) c.add(e);
  }
  return c;
}

void add_edge_valence_checks(const Topology& topo, ValidationReport& report) {
  report.checks.push_back(interior_valence_2_check(topo));
}

}  // namespace hexproof::validators
