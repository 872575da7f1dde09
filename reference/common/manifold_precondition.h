// The precondition of the stages built from a Topology alone (SingularityGraph, BaseComplex,
// FineDual): a manifold mesh without degenerate hexes. require_analysable checks the same on a
// HexMesh before any stage runs; this check is the stages' own, so that a caller who skips it
// gets one clear sentence instead of wrong output or a crash.
#pragma once

#include "reference/topology/topology.h"

namespace hexproof::detail {

// Throws InvalidMeshError "<stage> requires a manifold mesh: ..." naming the first problem:
// a hex with a repeated vertex, a face used by three or more hexes, or an edge whose hexes do
// not form a single fan. O(hexes) when the mesh is fine.
void require_manifold_topology(const Topology& topo, const char* stage);

}  // namespace hexproof::detail
