// An interior edge must lie in at least three hexes: going round it, the hexes' angles at the
// edge add up to 360 degrees and each is below 180 in a good hex. An interior edge in exactly
// two hexes is the primal form of a dual 2-cell bounded by two chord segments only ([SJ08]
// section 3.1.1); definition and hand-worked case in docs/definitions.md ("Valence-2 interior
// edges").
#pragma once

#include "reference/topology/topology.h"
#include "validators/validation_report.h"

namespace hexproof::validators {

// `interior_edge_of_valence_2` (an error, element "edge"): the edges off the boundary whose fan
// is closed with exactly two hex slots. Registered in validate() after the Mitchell checks.
CheckResult interior_valence_2_check(const Topology& topo);
void add_edge_valence_checks(const Topology& topo, ValidationReport& report);

}  // namespace hexproof::validators
