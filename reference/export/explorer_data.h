// The data blob of the browser explorer (`hexproof explore`, `analyze --out`): what the page's
// views draw, as little-endian typed arrays in base64, and the JSON report sections its numbers
// come from. Layout of every array: docs/explorer.md ("Data").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/base_complex/base_complex.h"
#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof {

// The stages' results the page shows. `mesh`, `topo` and `validation_json` are always set; the
// analysis pointers are all set (an analysed mesh) or all null (a mesh whose structure is not
// defined: the page then shows the validation only, with `reason`).
struct ExplorerInputs {
  std::string title;             // the mesh file name
  std::string summary;           // the text `hexproof analyze` prints
  std::string reason;            // why the analysis was not done (empty when it was)
  nlohmann::json validation_json;  // the validation report as `hexproof validate --json` writes it
  const HexMesh* mesh = nullptr;
  const Topology* topo = nullptr;
  const SingularityGraph* sing = nullptr;
  const BaseComplex* bc = nullptr;
  const FineDual* dual = nullptr;
  const SheetDecomposition* sheets = nullptr;
  const DualSurfaceAnalyses* duals = nullptr;
  const ConstraintReport* constraints = nullptr;

  bool analysed() const { return bc != nullptr; }
};

// {"format": "hexproof-explorer-1", "title", "summary": [lines], "analysed", "reason",
//  "report": {...JSON report sections...}, "arrays": {name: {"type": "f32"|"u32"|"u8",
//  "count", "data": base64}}}. Deterministic: the same inputs give the same bytes.
nlohmann::json explorer_data(const ExplorerInputs& in);

// One typed array of the blob decoded back (for tests and tools): the values as doubles (exact
// for u32 and u8; f32 widened).
std::vector<double> explorer_array(const nlohmann::json& data, const std::string& name);

}  // namespace hexproof
