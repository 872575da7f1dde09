// report.md for `hexproof analyze --out DIR`: the summary, the sheets and relations as tables,
// and the matrix views embedded, so that one folder tells the story of a mesh.
#pragma once

#include <filesystem>
#include <string>

#include <vector>

#include "reference/dual/fine_dual.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/sheets/sheet_decomposition.h"

namespace hexproof {

// What report.md shows beyond the sheets: the dual surfaces (may be null), the chord matrix SVGs
// written beside it, and further markdown sections (e.g. the constraints) appended as given.
struct ReportExtras {
  const DualSurfaceAnalyses* duals = nullptr;
  std::vector<std::string> chord_svgs;
  std::string sections;
  bool explorer = false;  // explorer.html was written beside it
};

// `summary` is the text the command printed (validation and structure summary lines).
void write_report_md(const std::string& mesh_name, const std::string& summary, const SheetDecomposition& sheets,
                     const std::filesystem::path& dir, const ReportExtras& extras = {});

}  // namespace hexproof
