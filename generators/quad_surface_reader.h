// Reading the quad surface a sweep starts from (generate sweep --quads FILE).
#pragma once

#include <filesystem>

#include "generators/sweep.h"

namespace hexproof::generators {

// Reads a quad surface: Medit .mesh (read by reference/io/medit_reader.h: Vertices and
// Quadrilaterals, 1-based; Dimension 2 or 3; edges, corners, hexahedra and the like are skipped,
// triangles refused) or Wavefront .obj
// ("v x y z" and "f a b c d", with a/b/c index forms and negative indices). Vertices no quad
// uses are dropped. Throws ParseError naming the file and the line of the problem.
QuadSurface read_quad_surface(const std::filesystem::path& path);

}  // namespace hexproof::generators
