// JSON section `constraints` ([SJ08] boundary and quality constraints, docs/constraints.md)
// and a few summary lines for people.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reference/constraints/constraints.h"
#include "reference/report/json_stream.h"
#include "reference/topology/topology.h"

namespace hexproof {

// Long per-element lists (transition hexes, doublets, near-doublets) are cut to this many
// entries; the counts next to them are always complete.
inline constexpr std::size_t kConstraintListLimit = 1000;

// Fixed keys: `surfaces`, `curves`, `vertices` (counts), `surfaces_multi_sheet` (list),
// `sheets` (per-sheet quality list); the rest is described in docs/constraints.md. With
// `lists` false the per-surface, per-curve and per-vertex lists and the long lists are left
// empty (counts, `surfaces_multi_sheet` and `sheets` stay).
// `report` must have been measured on `topo` (measure_constraints): throws UsageError when its
// per-edge flags or near-doublet ids do not fit `topo`. With `deferred`, the per-sheet list is a
// placeholder written by its writer (write_json_stream); without, it is built at once.
nlohmann::json constraints_to_json(const Topology& topo, const ConstraintReport& report, bool lists = true,
                                   DeferredJson* deferred = nullptr);

// Lines like "features: 6 surfaces, 12 curves, 8 vertices (dihedral angle > 30 deg)".
std::string constraints_summary(const ConstraintReport& report);

}  // namespace hexproof
