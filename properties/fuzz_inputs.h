// Inputs for fuzzing meshers (`hexproof fuzz --input surface`): random closed triangle
// surfaces built from the shapes of generators/surfaces.h (random sizes, resolutions and a
// smooth radial bump), checked closed and free of self-intersections with CGAL and written by
// CGAL as OFF (or any format CGAL's polygon-soup writer knows, from the extension).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "generators/random.h"
#include "generators/surfaces.h"

namespace hexproof::properties {

struct SurfaceRecipe {
  std::string shape;           // sphere, ellipsoid, torus, box-hole
  int level = 0;               // sphere/ellipsoid subdivision, torus resolution step
  double a = 1, b = 1, c = 1;  // ellipsoid axes, or torus radii (a, b)
  double bump = 0;             // amplitude of the radial bump (0: none)
  std::uint64_t seed = 0;      // the bump's direction
};

SurfaceRecipe random_surface_recipe(generators::SplitMix64& rng);
std::string describe(const SurfaceRecipe& r);
generators::TriangleSurface build_surface(const SurfaceRecipe& r);
// Coarser surfaces for shrinking a finding: a lower level, no bump, a sphere for another shape.
std::vector<SurfaceRecipe> coarser_surfaces(const SurfaceRecipe& r);

// With CGAL: whether the surface is closed, a 2-manifold and free of self-intersections.
bool surface_is_closed_and_embedded(const generators::TriangleSurface& s);
// Writes with CGAL's polygon-soup writer (.off, .obj, .stl, .ply by extension), or as a Medit
// surface (Vertices and Triangles) for .mesh. Throws
// std::runtime_error when the file cannot be written.
void write_surface(const generators::TriangleSurface& s, const std::filesystem::path& path);

}  // namespace hexproof::properties
