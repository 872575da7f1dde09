// The `dual_surfaces` JSON section (docs/report.schema.json): per base-complex sheet, its dual
// surface (counts, Euler characteristic, orientability, crossings), the surface's 2D base
// complex, its chords, their relations, main chords and complexity.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/report/json_stream.h"

namespace hexproof {

using DualSurfaceAnalyses = std::vector<std::unique_ptr<DualSurfaceAnalysis>>;

// With `lists`, each chord's components, links and skeleton points are included. With
// `deferred`, the per-surface list is written later by write_json_stream (`duals` must
// outlive it).
nlohmann::json dual_surfaces_json(const DualSurfaceAnalyses& duals, bool lists = true,
                                  DeferredJson* deferred = nullptr);
std::string dual_surfaces_summary(const DualSurfaceAnalyses& duals);

}  // namespace hexproof
