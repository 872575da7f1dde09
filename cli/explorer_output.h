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
// `head_start`: the arrays made beside the analysis's constraints stage (explorer_head_start).
// `derive`: ExplorerInputs::derive (false: `explore --all-arrays`).
bool write_explorer_file(const AnalyzedMesh& m, const std::filesystem::path& path,
                         ExplorerHeadStart* head_start = nullptr, bool derive = true);

// Sets `options` to make the page's dual-surface arrays in `head_start` beside the constraints
// stage (a build without the explorer: nothing). `head_start` must outlive the analysis, which
// waits for the work when it goes.
void explorer_head_start(AnalysisOptions& options, ExplorerHeadStart& head_start);


}  // namespace hexproof::cli
