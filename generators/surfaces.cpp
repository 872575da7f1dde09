#include "generators/surfaces.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "generators/polycube.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"

namespace hexproof::generators {
namespace {

using u32 = std::uint32_t;

void normalise(double* p) {
  const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  for (int k = 0; k < 3; ++k) p[k] /= n;
}

}  // namespace

TriangleSurface sphere_surface(int levels) {
  TriangleSurface s;
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double v[12][3] = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : v) {
    double q[3] = {p[0], p[1], p[2]};
    normalise(q);
    s.points.insert(s.points.end(), q, q + 3);
  }
  s.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<u32, u32>, u32> mid;  // generator code, small inputs
    auto midpoint = [&](u32 a, u32 b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      double q[3];
      for (int k = 0; k < 3; ++k) q[k] = 0.5 * (s.points[3 * a + k] + s.points[3 * b + k]);
      normalise(q);
      const u32 id = static_cast<u32>(s.points.size() / 3);
      s.points.insert(s.points.end(), q, q + 3);
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<u32, 3>> next;
    for (const auto& tri : s.triangles) {
      const u32 ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]), ca = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], ab, ca});
      next.push_back({tri[1], bc, ab});
      next.push_back({tri[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.triangles = std::move(next);
  }
  return s;
}

TriangleSurface ellipsoid_surface(double a, double b, double c, int levels) {
  TriangleSurface s = sphere_surface(levels);
  for (std::size_t i = 0; i < s.points.size(); i += 3) {
    s.points[i] *= a;
    s.points[i + 1] *= b;
    s.points[i + 2] *= c;
  }
  return s;
}

TriangleSurface torus_surface(double R, double r, int nu, int nv) {
  TriangleSurface s;
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * std::numbers::pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = 2 * std::numbers::pi * j / nv;
      s.points.push_back((R + r * std::cos(v)) * std::cos(u));
      s.points.push_back((R + r * std::cos(v)) * std::sin(u));
      s.points.push_back(r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return static_cast<u32>(((i % nu) * nv) + (j % nv)); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      // Outward: (u, v) increasing is counter-clockwise seen from outside.
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return s;
}

TriangleSurface box_hole_surface() {
  std::vector<Voxel> voxels;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (x != 1 || y != 1) voxels.push_back({x, y, 0});
  const HexMesh m = make_polycube(voxels, 1);
  const Topology topo = Topology::build(m);
  TriangleSurface s;
  s.points = m.coords;
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    if (!topo.face_on_boundary(FaceId(f))) continue;
    const auto v = topo.face_vertices(FaceId(f));  // outward (the boundary face's only half-face)
    s.triangles.push_back({v[0].value, v[1].value, v[2].value});
    s.triangles.push_back({v[0].value, v[2].value, v[3].value});
  }
  return s;
}

TriangleSurface builtin_surface(const std::string& name) {
  if (name == "sphere") return sphere_surface();
  if (name == "ellipsoid") return ellipsoid_surface(2.0, 1.0, 0.7);
  if (name == "torus") return torus_surface();
  if (name == "box-hole") return box_hole_surface();
  throw UsageError("unknown shape '" + name + "' (expected sphere, ellipsoid, torus or box-hole)");
}

}  // namespace hexproof::generators
