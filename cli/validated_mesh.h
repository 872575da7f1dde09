// The first stages every command that checks a mesh runs: read, build the topology, validate.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/mesh_input.h"
#include "cli/progress.h"
#include "reference/io/mesh_io.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

namespace hexproof::cli {

struct ValidatedMesh {
  std::string path;
  ReadResult read;
  std::optional<UnglueReport> unglued;  // with --unglue: what was split
  Topology topo;  // views read.mesh: the struct is held by pointer and never moved
  validators::ValidationReport report;

  // The validation report as JSON, with `file` and `format` (and `unglued` with --unglue).
  nlohmann::json json() const;
};

// Throws InvalidMeshError, naming `path`, when the mesh has no hexahedra (nothing to report on).
void require_hexes(const std::string& path, const HexMesh& mesh);

// Throws ParseError for unreadable input, InvalidMeshError for a mesh with no hexahedra.
std::unique_ptr<ValidatedMesh> load_and_validate(const std::string& path, Progress& progress,
                                                 const MeshInput& input = {});

}  // namespace hexproof::cli
