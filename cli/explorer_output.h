// The explorer page of an analysed mesh: `hexproof explore` and `analyze --out DIR`
// (DIR/explorer.html) write it.
#pragma once

#include <filesystem>

#include "cli/analyzed_mesh.h"
#include "reference/export/explorer_data.h"

namespace hexproof::cli {

// What the page shows of `m` (which must outlive the result): every stage when it was
// analysed, else the boundary, the validation and the reason.
ExplorerInputs explorer_inputs(const AnalyzedMesh& m);

// Writes the page; returns false (with a note on stderr) in a build without the explorer.
bool write_explorer_file(const AnalyzedMesh& m, const std::filesystem::path& path);

}  // namespace hexproof::cli
