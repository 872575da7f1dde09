// Closed triangle surfaces for the tet-split generator: built-in shapes (user files are read by
// generators/surface_reader.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hexproof::generators {

struct TriangleSurface {
  std::vector<double> points;                           // 3 per point
  std::vector<std::array<std::uint32_t, 3>> triangles;  // outward, counter-clockwise
};

// Subdivision levels a sphere may have: 20 * 4^8 (1.3M) triangles at most.
inline constexpr int kMaxSphereLevels = 8;

// Unit sphere: an icosahedron split `levels` times, pushed onto the sphere. Throws UsageError
// unless 0 <= levels <= kMaxSphereLevels.
TriangleSurface sphere_surface(int levels = 2);
// The sphere scaled by (a, b, c). Throws UsageError unless a, b, c are positive and finite (and
// as sphere_surface does).
TriangleSurface ellipsoid_surface(double a, double b, double c, int levels = 2);
// Torus around z with radii R > r, nu x nv samples. Throws UsageError unless 0 < r < R (finite)
// and 3 <= nu, nv <= 4096.
TriangleSurface torus_surface(double R = 2.0, double r = 0.75, int nu = 24, int nv = 12);
// A 3 x 3 x 1 box with a 1 x 1 square hole through it (genus 1), as the triangulated boundary
// of the 8 unit cubes around the hole.
TriangleSurface box_hole_surface();
// "sphere", "ellipsoid", "torus" or "box-hole"; throws UsageError otherwise.
TriangleSurface builtin_surface(const std::string& name);

}  // namespace hexproof::generators
