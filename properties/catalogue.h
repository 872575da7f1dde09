// The whole property catalogue by name, for the test suite, the corpus check and other tools:
// every single-mesh property (topology, structure, dual constraints, base-complex invariants,
// metric properties) and every operation law, run on one mesh. docs/properties.md lists them
// with the reason each must hold.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "properties/mesh_analysis.h"

namespace hexproof::properties {

struct PropertyResult {
  std::string group;      // "topology", "dual", "base complex", "metric", "laws"
  std::string name;       // the library function's name
  std::string violation;  // empty when the property holds
};

// The single-mesh properties, in catalogue order.
std::vector<PropertyResult> check_mesh_properties(const MeshAnalysis& a);

// The operation laws on `mesh` (valid and analysable), their parameters (relabel and perturb
// seeds, mirror axis, dice factor, the pillowed ball, the diced sheet) drawn from `seed`.
// `dice_all` also runs the laws that dice every sheet (k^3 more hexes), which callers skip
// for large meshes.
std::vector<PropertyResult> check_operation_laws(const HexMesh& mesh, std::uint64_t seed, bool dice_all = true);

// Every name the two functions above report, in order.
std::vector<std::string> catalogue_names();

}  // namespace hexproof::properties
