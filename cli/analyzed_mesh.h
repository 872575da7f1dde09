// What `hexproof analyze` and `hexproof explore` share: read a mesh file and run the pipeline
// (hexproof::analyze) on it with the command line's options and progress lines.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/mesh_input.h"
#include "cli/progress.h"
#include "reference/analysis/analysis.h"
#include "reference/io/mesh_io.h"

namespace hexproof::cli {

struct AnalyzedMesh {
  std::string path;
  ReadInfo info;
  Analysis analysis;
  std::optional<UnglueReport> unglued = std::nullopt;  // with --unglue: what was split

  // `doc` with the `file` and `format` keys (and `unglued` with --unglue) of the command's JSON report.
  nlohmann::json with_source(nlohmann::json doc) const;
  // The text the command prints: "file:" and the analysis summary, or, when the structure
  // could not be analysed, the refusal line and the validation summary that explains it.
  std::string summary() const;
};

// The pipeline options of the commands' --profile NAME, --angle DEG and --no-tags.
AnalysisOptions analysis_options(const std::string& profile, double angle_deg, bool no_tags);

// Throws ParseError for unreadable input, InvalidMeshError for a mesh with no hexahedra.
AnalyzedMesh read_and_analyze(const std::string& path, AnalysisOptions options, Progress& progress,
                              const MeshInput& input = {});

}  // namespace hexproof::cli
