// Medit .mesh (ASCII) reader. See docs/formats.md for what it accepts and refuses.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// Reads the text of a Medit ASCII file. Throws ParseError naming `path` and the line. The
// feature-tag sections (Edges, Ridges, Corners) are still listed as skipped, and their entries
// are carried in `mesh.feature_tags` (present when any of them has entries).
ReadResult read_medit(std::string_view text, const std::string& path);

// The quadrilaterals of a Medit file and the vertices of the file, for a surface to sweep
// (generators/quad_surface_reader.h).
struct MeditQuadSurface {
  std::vector<double> points;                       // 3 per vertex (z = 0 in a Dimension 2 file)
  std::vector<std::array<std::uint32_t, 4>> quads;  // 0-based, every one naming a vertex of the file
  std::vector<std::uint64_t> lines;                 // the line of each quadrilateral
};

// Reads the same sections by the same rules as read_medit, with these differences: Dimension
// may also be 2, Quadrilaterals are read and Hexahedra skipped, a non-empty Triangles section
// is refused (a sweep takes quadrilaterals only), other volume cells are skipped. Throws
// ParseError naming `path` and the line.
MeditQuadSurface read_medit_quads(std::string_view text, const std::string& path);

}  // namespace hexproof::io
