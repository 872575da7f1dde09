// Sweeping a quad surface into layers of hexes: extruded along a straight line or revolved
// around the z axis, each layer optionally twisted about the sweep axis. The cross-section can
// be a built-in disk (an O-grid: a square block inside a ring), annulus, polygon fan or square,
// or a user quad surface (Medit .mesh with Quadrilaterals, or .obj with quad faces), planar or
// not. Revolving through a full loop glues the last layer to the first; with a twist, through
// the symmetry of the cross-section that the total twist maps it onto, which is how quarter
// turns give self-intersecting or Moebius sheets.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

struct QuadSurface {
  std::vector<double> points;                       // 3 per point
  std::vector<std::array<std::uint32_t, 4>> quads;  // any consistent orientation
};

// Built-in cross-sections in the plane z = 0, centred on the origin, counter-clockwise seen
// from +z. `size` is the resolution: square: size x size cells on [-0.5, 0.5]^2; disk: a unit
// disk whose inner square has size x size cells, wrapped by a ring of r = max(1, size / 2)
// layers of 4 size quads each (size^2 + 4 size r quads; the four inner-square corners have
// valence 3); annulus: radii 0.5 and 1 with `size` cells across
// and 4 size around; fan: a regular `size`-gon split into `size` quads around a centre of
// valence `size` (>= 3). Throws UsageError for an unknown name or a bad size.
QuadSurface builtin_quads(const std::string& name, std::uint32_t size);

struct SweepOptions {
  bool revolve = false;
  // Extrusion layers, or revolution steps.
  std::uint32_t layers = 1;
  // Extrusion: total length, along `direction` (zero vector: the surface's area-weighted
  // average normal).
  double height = 1.0;
  std::array<double, 3> direction{0, 0, 0};
  // Revolution around the z axis through the origin; 360 closes the loop.
  double angle_degrees = 360;
  // Rotation of each layer relative to the previous one, about the sweep axis (the line through
  // the cross-section's centroid along the sweep direction).
  double twist_degrees = 0;
};

// Sweeps `base`. Vertex (p, l) of layer l has id l * points + p (a closed loop has `layers`
// vertex layers); hex (q, l) has id l * quads + q, its bottom the quad at layer l. The surface
// is oriented consistently (each connected part so that it faces the sweep direction), so
// every hex is positively oriented. Throws InputError when the surface is not a manifold
// oriented quad surface, when a quad does not face the sweep direction (the sweep would
// fold), or when some hex of the result would be inverted or flat (scaled Jacobian <= 0), so
// that every mesh it returns is geometrically valid; UsageError for options out of range or a
// closed loop whose total twist is not a symmetry of the cross-section.
HexMesh sweep(const QuadSurface& base, const SweepOptions& options);

// A built-in cross-section moved into the meridian half-plane beside the z axis for a
// revolution: (x, y, z) becomes (radius + x, -z, y), so the plane z = 0 becomes y = 0.
QuadSurface place_for_revolve(QuadSurface surface, double radius);

}  // namespace hexproof::generators
