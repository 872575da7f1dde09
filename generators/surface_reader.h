// Reading a user's closed surface (tetsplit, octree and cut take one) with CGAL, in a file of
// its own so that CGAL's headers compile once.
#pragma once

#include <filesystem>

#include "generators/surfaces.h"

namespace hexproof::generators {

// Reads a closed triangle (or polygon, triangulated) surface with CGAL. Throws
// std::runtime_error naming the file when it cannot be read or is not a closed surface.
TriangleSurface read_surface(const std::filesystem::path& path);

}  // namespace hexproof::generators
