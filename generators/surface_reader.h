// Reading a user's closed surface (tetsplit, octree and cut take one), in a file of its own so
// that CGAL's headers compile once.
#pragma once

#include <filesystem>

#include "generators/surfaces.h"

namespace hexproof::generators {

// Reads a closed triangle (or polygon, triangulated) surface: .off, .obj and .stl with
// hexproof's polygon soup reader (generators/polygon_soup_reader.h), any other format CGAL
// reads (.ply, ...) with CGAL. Throws ParseError naming the file (and for the first three the
// line) when it cannot be read, InputError at the first polygon with an edge on one polygon
// only (not closed) or on three or more (not a manifold).
TriangleSurface read_surface(const std::filesystem::path& path);

}  // namespace hexproof::generators
