// The validity checker behind `hexproof validate MESH [--json FILE|-]`: runs every check family
// in a fixed order and gathers the results in one ValidationReport. Checks and their meaning are
// listed in docs/definitions.md; the JSON form in docs/report.schema.json.
#pragma once

#include <string>

#include "reference/common/step_progress.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "validators/validation_report.h"

namespace hexproof::validators {

struct ValidateOptions {
  // Run the geometric checks (Jacobians, exact orientation, quality statistics). Off, the report
  // has only the combinatorial checks and quality.computed is false.
  bool geometry = true;
  // Hears the fraction done after each family of checks.
  detail::StepProgress progress;
};

// Validates a mesh and its topology (built from that same mesh by Topology::build). Never throws
// on a bad mesh: every defect becomes a failed check. Checks come in this order: combinatorial,
// boundary, Mitchell's, geometric (see the add_*_checks functions for the names).
ValidationReport validate(const HexMesh& mesh, const Topology& topo, const ValidateOptions& options = {});

// The human-readable report `hexproof validate` prints by default: counts, the verdict, failed
// checks and warnings with their first ids, Euler characteristics and the quality statistics.
// Ends with a newline.
std::string format_summary(const ValidationReport& report);

}  // namespace hexproof::validators
