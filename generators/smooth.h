// Laplacian smoothing that never tangles: used after pillowing and cutting to spread the new
// inner vertices, where a plain average could fold a hex near a sharp corner of the shrink set.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof::generators {

// Which moves smooth_vertices keeps.
enum class SmoothRule {
  kPositive,  // every hex at the vertex keeps a positive scaled Jacobian
  kNoWorse,   // ... and the smallest scaled Jacobian at the vertex does not drop ("smart" Laplacian)
};

// `passes` sweeps over `vertices` in the given order (Gauss-Seidel, so the result is
// deterministic), moving each to the average of its edge neighbours. A move is kept only when
// the rule holds afterwards; otherwise the vertex stays. `topo` is the topology of `mesh` (only
// coordinates change). Returns the number of moves kept.
std::size_t smooth_vertices(HexMesh& mesh, const Topology& topo, std::span<const std::uint32_t> vertices, int passes,
                            SmoothRule rule = SmoothRule::kPositive);

// The smallest scaled Jacobian over the hexes at vertex v (1e300 when it has none).
double min_scaled_jacobian_at(const HexMesh& mesh, const Topology& topo, std::uint32_t v);

}  // namespace hexproof::generators
