// ParaView files and pictures of the multi-level structure (`hexproof analyze --out DIR`,
// [Xu18] §3.1 and 5):
//   sheets.vtu                the hexes, one cell array `main_sheet_<id>` per main sheet (the
//                             multiplicity of its visit to the hex's component, 0 if none) and
//                             `main_sheet` (the smallest main sheet through the hex, -1 if none)
//   dual_surfaces.vtu         per hex and axis, the mid-quad through the midpoints of its four
//                             edges of that axis (so dual surfaces follow the geometry), with
//                             `sheet`, `component` and `main` (1 for a main sheet)
//   dual_surfaces_coarse.vtu  the dual surfaces as built: one polygon per sheet visit, with
//                             `sheet`, `component` and `component_2d`
//   chords.vtu                chord skeleton polylines with `chord`, `sheet`, `main_chord`
//   chord_matrix_sheet_<id>.svg  the chord matrix of each main sheet's dual surface
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "reference/base_complex/base_complex.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/sheets/sheet_decomposition.h"

namespace hexproof {

// Returns the names of the SVG files written (for report.md and PNG conversion).
std::vector<std::string> write_multilevel_files(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc,
                                                const SheetDecomposition& sheets, const DualSurfaceAnalyses& duals,
                                                const std::filesystem::path& dir);

}  // namespace hexproof
