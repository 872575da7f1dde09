// report.md for `hexproof analyze --out DIR`: the summary, the sheets and relations as tables,
// and the matrix views embedded, so that one folder tells the story of a mesh.
#pragma once

#include <filesystem>
#include <string>

#include "reference/dual/fine_dual.h"
#include "reference/sheets/sheet_decomposition.h"

namespace hexproof {

// `summary` is the text the command printed (validation and structure summary lines).
void write_report_md(const std::string& mesh_name, const std::string& summary, const SheetDecomposition& sheets,
                     const std::filesystem::path& dir);

}  // namespace hexproof
