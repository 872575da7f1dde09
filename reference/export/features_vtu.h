// features.vtu (`hexproof constraints --out DIR`): the boundary features for ParaView in one
// unstructured grid: the boundary quads (VTK_QUAD) with their `surface` and `capturing_sheet`,
// one polyline (VTK_POLY_LINE) per feature curve with its `curve` id, and one VTK_VERTEX per
// feature vertex with its index in `vertex`. Cell array `kind` is 0 quad, 1 curve, 2 vertex;
// ids that do not apply to a cell are -1. ASCII data, deterministic bytes.
#pragma once

#include <filesystem>
#include <string>

#include "reference/constraints/constraints.h"

namespace hexproof {

std::string features_vtu(const HexMesh& mesh, const Topology& topo, const FineDual& dual,
                         const BoundaryFeatures& features);
// Creates `dir` when needed. Throws std::runtime_error naming the path when it cannot be written.
void write_features_vtu(const HexMesh& mesh, const Topology& topo, const FineDual& dual,
                        const BoundaryFeatures& features, const std::filesystem::path& dir);

}  // namespace hexproof
