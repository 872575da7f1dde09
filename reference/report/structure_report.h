// JSON sections and the people's summary for the structure of a mesh: `singularities` and
// `base_complex` (docs/report.schema.json). Counts are integers under fixed keys; per-entity
// lists use vertex ids (which another tool can match) next to hexproof's own edge/face ids.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reference/base_complex/base_complex.h"
#include "reference/report/json_stream.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof {

// With `lists` false only the counts are written (the per-entity lists of a large mesh run to
// tens of megabytes).
// With `deferred`, the curve list is written later (`sing` must outlive the writing).
nlohmann::json singularities_json(const Topology& topo, const SingularityGraph& sing, bool lists = true,
                                  DeferredJson* deferred = nullptr);
// With `deferred`, the large lists are placeholders written later by write_json_stream (topo
// and bc must then outlive the writing); without, the whole section is built here.
nlohmann::json base_complex_json(const Topology& topo, const BaseComplex& bc, bool lists = true,
                                 DeferredJson* deferred = nullptr);

// A few lines for people: singular edges by valence, curves, V_B, E_B, F_B, H_B, sizes.
// `sing` and `bc` must have been built from `topo`: throws UsageError when their sizes do not fit.
std::string structure_summary(const Topology& topo, const SingularityGraph& sing, const BaseComplex& bc);

}  // namespace hexproof
