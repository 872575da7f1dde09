// DIR/explorer.html for `hexproof analyze --out DIR`.
#pragma once

#include <filesystem>

#include "reference/export/explorer_data.h"

namespace hexproof::cli {

// Writes the page; returns false (with a note on stderr) in a build without the explorer.
bool write_explorer_file(const ExplorerInputs& inputs, const std::filesystem::path& path);

}  // namespace hexproof::cli
