// VTK XML (.vtu) files of polylines and polygons, for what people look at in ParaView beside
// the mesh: singular curves, chord skeletons, dual surfaces. ASCII data, deterministic bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof {

struct Polylines {
  std::vector<double> points;             // 3 per point
  std::vector<std::uint32_t> offsets{0};  // per line, CSR into `point_ids`
  std::vector<std::uint32_t> point_ids;
  // VTK cell type per line (e.g. 9 quad, 7 polygon); empty means every cell is a polyline (4).
  std::vector<std::uint8_t> cell_types;
  // Integer cell arrays, one value per line.
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> cell_ints;

  std::size_t line_count() const { return offsets.size() - 1; }
};

// The .vtu text. Throws UsageError when the lines are not well formed: offsets not running from
// 0 to point_ids.size() without decreasing, a point id without its point, or cell_types or a
// cell array whose length is not line_count().
std::string polylines_vtu(const Polylines& lines);
// Throws as polylines_vtu does, and std::runtime_error naming the path when it cannot be
// written.
void write_polylines_vtu(const Polylines& lines, const std::filesystem::path& path);

}  // namespace hexproof
