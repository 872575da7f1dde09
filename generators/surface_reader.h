// Reading a user's closed surface (tetsplit, octree and cut take one) with CGAL, in a file of
// its own so that CGAL's headers compile once.
#pragma once

#include <filesystem>

#include "generators/surfaces.h"

namespace hexproof::generators {

// Reads a closed triangle (or polygon, triangulated) surface with CGAL (.off, .obj, .stl).
// Throws ParseError naming the file when CGAL cannot read it (or it has no point), InputError
// naming the file when the surface is not closed.
TriangleSurface read_surface(const std::filesystem::path& path);

}  // namespace hexproof::generators
