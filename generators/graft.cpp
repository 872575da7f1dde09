#include "generators/graft.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"

namespace hexproof::generators {
namespace {

// Flags the owners of the boundary quads whose centroid passes `inside`.
template <class Inside>
std::vector<std::uint8_t> owners_of_boundary_quads(const HexMesh& mesh, Inside inside) {
  const Topology topo = Topology::build(mesh);
  std::vector<std::uint8_t> shrink(mesh.hex_count(), 0);
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    if (!topo.face_on_boundary(FaceId(f))) continue;
    Point3 c;
    for (VertexId v : topo.face_vertices(FaceId(f))) {
      const Point3 p = mesh.point(v);
      c.x += p.x / 4;
      c.y += p.y / 4;
      c.z += p.z / 4;
    }
    if (inside(c)) shrink[topo.face_halffaces(FaceId(f))[0].hex().value] = 1;
  }
  return shrink;
}

}  // namespace

std::vector<std::uint8_t> hexes_under_boundary_box(const HexMesh& mesh, const std::array<double, 6>& box) {
  for (int k = 0; k < 3; ++k) {
    if (!(box[k] <= box[k + 3]))
      throw UsageError("box: each lower corner coordinate must be <= the upper one");
  }
  return owners_of_boundary_quads(mesh, [&](const Point3& c) {
    return c.x >= box[0] && c.x <= box[3] && c.y >= box[1] && c.y <= box[4] && c.z >= box[2] && c.z <= box[5];
  });
}

std::vector<std::uint8_t> hexes_under_boundary_ball(const HexMesh& mesh, const std::array<double, 3>& centre,
                                                    double radius) {
  if (!(radius >= 0) || !std::isfinite(radius)) throw UsageError("sphere: the radius must be >= 0");
  return owners_of_boundary_quads(
      mesh, [&](const Point3& c) { return std::hypot(c.x - centre[0], c.y - centre[1], c.z - centre[2]) <= radius; });
}

HexMesh graft(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink, double inset, int smooth_passes) {
  const auto n = std::count(shrink.begin(), shrink.end(), 1);
  if (n == 0) throw UsageError("graft: no boundary quad is in the region");
  if (static_cast<std::size_t>(n) == mesh.hex_count()) throw UsageError("graft: the region takes every hex");
  PillowOptions o;
  o.boundary_quads = false;
  o.inset = inset;
  o.smooth_passes = smooth_passes;
  return pillow(mesh, shrink, o);
}

}  // namespace hexproof::generators
