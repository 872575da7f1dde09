// The report `hexproof analyze MESH --json` writes, built in memory from a mesh: the
// validation sections, then (when the structure is defined) singularities, base_complex, dual,
// sheets, relations, matrix, main_sheets, complexity, profile, dual_surfaces and constraints
// (docs/report.schema.json).
#pragma once

#include <nlohmann/json.hpp>

#include "reference/matrix/complexity_matrix.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::properties {

// `analysis.done` is false, with the reason, when the mesh is not analysable. No `file` or
// `format` key: the caller knows where the mesh came from.
nlohmann::json reference_report(const HexMesh& mesh, MetricProfile profile = MetricProfile::kPaper);

}  // namespace hexproof::properties
