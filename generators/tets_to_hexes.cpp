#include "generators/tets_to_hexes.h"

#include <algorithm>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

using u32 = std::uint32_t;

double orient(const double* a, const double* b, const double* c, const double* d) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  return ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
}

// Sorted id tuples of the new points: edges (2 ids), faces (3 ids), padded with the marker.
using Key = std::array<u32, 3>;
constexpr u32 kPad = 0xFFFFFFFFu;

}  // namespace

HexMesh split_tets(const std::vector<double>& points, const std::vector<u32>& tets_in) {
  const std::size_t np = points.size() / 3, nt = tets_in.size() / 4;
  std::vector<u32> tets = tets_in;
  for (std::size_t t = 0; t < nt; ++t) {
    u32* q = &tets[4 * t];
    for (int i = 0; i < 4; ++i) {
      if (q[i] >= np) throw InputError("tet " + std::to_string(t) + " references a missing point");
      for (int j = 0; j < i; ++j) {
        if (q[i] == q[j]) throw InputError("tet " + std::to_string(t) + " has a repeated vertex");
      }
    }
    if (orient(&points[3 * q[0]], &points[3 * q[1]], &points[3 * q[2]], &points[3 * q[3]]) < 0) std::swap(q[2], q[3]);
  }
  // Every edge and face key, sorted and unique: their ranks are the new point ids.
  std::vector<Key> edge_keys, face_keys;
  auto edge_key = [](u32 a, u32 b) { return Key{std::min(a, b), std::max(a, b), kPad}; };
  auto face_key = [](u32 a, u32 b, u32 c) {
    Key k{a, b, c};
    std::sort(k.begin(), k.end());
    return k;
  };
  for (std::size_t t = 0; t < nt; ++t) {
    const u32* q = &tets[4 * t];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edge_keys.push_back(edge_key(q[i], q[j]));
    for (int skip = 0; skip < 4; ++skip) {
      u32 f[3];
      int n = 0;
      for (int i = 0; i < 4; ++i) {
        if (i != skip) f[n++] = q[i];
      }
      face_keys.push_back(face_key(f[0], f[1], f[2]));
    }
  }
  for (auto* keys : {&edge_keys, &face_keys}) {
    std::sort(keys->begin(), keys->end());
    keys->erase(std::unique(keys->begin(), keys->end()), keys->end());
  }
  HexMesh m;
  m.coords = std::vector<double>(points.begin(), points.begin() + 3 * np);
  const u32 edge_base = static_cast<u32>(np);
  for (const Key& k : edge_keys) {
    m.add_vertex(0.5 * (points[3 * k[0]] + points[3 * k[1]]), 0.5 * (points[3 * k[0] + 1] + points[3 * k[1] + 1]),
                 0.5 * (points[3 * k[0] + 2] + points[3 * k[1] + 2]));
  }
  const u32 face_base = static_cast<u32>(m.vertex_count());
  for (const Key& k : face_keys) {
    double c[3] = {0, 0, 0};
    for (u32 v : k) {
      for (int d = 0; d < 3; ++d) c[d] += points[3 * v + d] / 3.0;
    }
    m.add_vertex(c[0], c[1], c[2]);
  }
  const u32 cell_base = static_cast<u32>(m.vertex_count());
  for (std::size_t t = 0; t < nt; ++t) {
    double c[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      for (int d = 0; d < 3; ++d) c[d] += points[3 * tets[4 * t + i] + d] / 4.0;
    }
    m.add_vertex(c[0], c[1], c[2]);
  }
  auto mid = [&](u32 a, u32 b) {
    return edge_base +
           static_cast<u32>(std::lower_bound(edge_keys.begin(), edge_keys.end(), edge_key(a, b)) - edge_keys.begin());
  };
  auto cen = [&](u32 a, u32 b, u32 c) {
    return face_base + static_cast<u32>(std::lower_bound(face_keys.begin(), face_keys.end(), face_key(a, b, c)) -
                                        face_keys.begin());
  };
  // Even permutations putting each corner first keep the orientation positive.
  static constexpr int kCorners[4][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 1, 0, 2}};
  for (std::size_t t = 0; t < nt; ++t) {
    for (const auto& p : kCorners) {
      const u32 a = tets[4 * t + p[0]], b = tets[4 * t + p[1]], c = tets[4 * t + p[2]], d = tets[4 * t + p[3]];
      m.add_hex({a, mid(a, b), cen(a, b, c), mid(a, c), mid(a, d), cen(a, b, d), cell_base + static_cast<u32>(t),
                 cen(a, c, d)});
    }
  }
  return m;
}

}  // namespace hexproof::generators
