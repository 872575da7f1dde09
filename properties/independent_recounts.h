// Properties that recount what a stage computed by a second, independent route: they catch a
// stage that is self-consistent but wrong (a bug planted in the relation count I, in the
// separation tracing or in the singular-vertex rule passes every consistency property but
// fails these). Each returns "" when it holds, else the first violation in words.
#pragma once

#include <string>

#include "reference/base_complex/base_complex.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// Every relation's shared components are exactly the components both sheets pass through, and
// its I is the number of groups of shared components joined through patches (recounted here
// from the patches' two sides, not from the decomposition's neighbour lists).
std::string relation_counts_recounted(const BaseComplex& bc, const SheetDecomposition& d);

// Every open singular curve starts and ends at singular vertices.
std::string open_curves_end_at_singular_vertices(const SingularityGraph& sing);

// No irregular edge lies inside a component: every face around an irregular edge is a complex
// face, so the hexes around it belong to components that meet there.
std::string irregular_edges_surrounded_by_complex_faces(const Topology& topo, const SingularityGraph& sing,
                                                        const BaseComplex& bc);

// The corner rule needs no bend case (docs/definitions.md, "Base complex"): every face around a
// complex edge is a complex face; two complex edges at a vertex never share a face unless a
// third complex edge meets them there; and the corners are exactly the singular vertices and
// the vertices whose number of complex edges is neither 0 nor 2.
std::string corners_need_no_bend_rule(const Topology& topo, const SingularityGraph& sing, const BaseComplex& bc);

}  // namespace hexproof::properties
