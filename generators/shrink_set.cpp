#include "generators/shrink_set.h"

#include <cmath>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::generators {

Point3 hex_centroid(const HexMesh& mesh, HexId h) {
  Point3 c;
  for (std::uint32_t v : mesh.hex(h)) {
    c.x += mesh.coords[3 * std::size_t{v}] / 8;
    c.y += mesh.coords[3 * std::size_t{v} + 1] / 8;
    c.z += mesh.coords[3 * std::size_t{v} + 2] / 8;
  }
  return c;
}

std::vector<std::uint8_t> hexes_in_box(const HexMesh& mesh, const std::array<double, 6>& box) {
  for (int k = 0; k < 3; ++k) {
    if (!(box[k] <= box[k + 3]))
      throw UsageError("box: each lower corner coordinate must be <= the upper one");
  }
  std::vector<std::uint8_t> in(mesh.hex_count(), 0);
  for (std::size_t h = 0; h < in.size(); ++h) {
    const Point3 c = hex_centroid(mesh, HexId(static_cast<std::uint32_t>(h)));
    in[h] = c.x >= box[0] && c.x <= box[3] && c.y >= box[1] && c.y <= box[4] && c.z >= box[2] && c.z <= box[5];
  }
  return in;
}

std::vector<std::uint8_t> hexes_in_sphere(const HexMesh& mesh, const std::array<double, 3>& centre, double radius) {
  if (!(radius >= 0) || !std::isfinite(radius)) throw UsageError("sphere: the radius must be >= 0");
  std::vector<std::uint8_t> in(mesh.hex_count(), 0);
  for (std::size_t h = 0; h < in.size(); ++h) {
    const Point3 c = hex_centroid(mesh, HexId(static_cast<std::uint32_t>(h)));
    const double dx = c.x - centre[0], dy = c.y - centre[1], dz = c.z - centre[2];
    in[h] = dx * dx + dy * dy + dz * dz <= radius * radius;
  }
  return in;
}

}  // namespace hexproof::generators
