// Finding the elements a stop's text talks about in its analysis: the base-complex sheet
// through a hex or a mesh edge, a vertex by its position.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/analysis/analysis.h"

namespace hexproof::tour {

// The base-complex sheet crossed by hex h along its local axis (0 x, 1 y, 2 z); kNone when
// that direction of h's component has no links.
std::uint32_t sheet_through_hex(const Analysis& an, std::uint32_t hex, int axis);
// The base-complex sheet whose links run parallel to mesh edge a-b (through a hex at that edge).
// Throws UsageError (a std::invalid_argument) when a-b is not an edge of a hex.
std::uint32_t sheet_along_edge(const Analysis& an, std::uint32_t a, std::uint32_t b);
// The fine dual sheet through mesh edge a-b (FineDual numbering); throws as sheet_along_edge.
std::uint32_t fine_sheet_along_edge(const Analysis& an, std::uint32_t a, std::uint32_t b);
// The vertex at (x, y, z) up to 1e-9; throws UsageError when there is none.
std::uint32_t vertex_at(const HexMesh& mesh, double x, double y, double z);
// Sorted, without repeats.
std::vector<std::uint32_t> sorted_unique(std::vector<std::uint32_t> ids);

}  // namespace hexproof::tour
