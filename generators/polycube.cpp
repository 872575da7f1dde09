#include "generators/polycube.h"

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>

#include "generators/random.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

// Whether the 2x2x2 block of cells around a lattice point, given as 8 occupancy bits (bit
// x + 2y + 4z), has a manifold boundary there: no edge at the point with only a diagonal pair
// of full cells around it, and the full cells and the empty cells each connected through
// shared faces inside the block (no cells meeting only at the point).
bool block_is_manifold(unsigned bits) {
  // Each of the 6 lattice edges at the point has 4 cells of the block around it: a diagonal
  // pair full and the other pair empty would pinch the boundary along that edge.
  for (unsigned axis = 0; axis < 3; ++axis) {
    const unsigned a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (unsigned side = 0; side < 2; ++side) {
      auto at = [&](unsigned ia, unsigned ib) { return bits >> ((side << axis) | (ia << a) | (ib << b)) & 1u; };
      if (at(0, 0) == at(1, 1) && at(1, 0) == at(0, 1) && at(0, 0) != at(1, 0)) return false;
    }
  }
  for (unsigned want : {bits, ~bits & 0xFFu}) {
    if (want == 0) continue;
    unsigned reached = want & (0u - want);  // lowest set bit
    for (bool grew = true; grew;) {
      grew = false;
      for (unsigned b = 0; b < 8; ++b) {
        if (!(reached >> b & 1u)) continue;
        for (unsigned axis = 0; axis < 3; ++axis) {
          const unsigned n = b ^ (1u << axis);
          if ((want >> n & 1u) && !(reached >> n & 1u)) {
            reached |= 1u << n;
            grew = true;
          }
        }
      }
    }
    if (reached != want) return false;
  }
  return true;
}

// Whether one inner copy of the lattice point can lie inside every boundary quad at it, as a
// padding layer needs for positive hexes: along each axis, all boundary quads across that axis
// must face the same way (at a "saddle", where four cells wind around the point, two parallel
// quads face opposite ways and no padding of straight-edged hexes is untangled).
bool block_is_paddable(unsigned bits) {
  for (unsigned axis = 0; axis < 3; ++axis) {
    bool towards_low = false, towards_high = false;
    for (unsigned c = 0; c < 8; ++c) {
      if (c >> axis & 1u) continue;
      const unsigned low = bits >> c & 1u, high = bits >> (c | (1u << axis)) & 1u;
      if (low == high) continue;
      (low ? towards_low : towards_high) = true;
    }
    if (towards_low && towards_high) return false;
  }
  return true;
}

}  // namespace

std::vector<Voxel> random_voxels(std::uint32_t count, std::uint64_t seed) {
  std::vector<Voxel> voxels;
  if (count == 0) return voxels;
  std::set<Voxel> occupied;  // generator-sized inputs: a tree is simple and deterministic
  voxels.push_back({0, 0, 0});
  occupied.insert({0, 0, 0});
  SplitMix64 rng(seed);
  static constexpr int kStep[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  const std::uint64_t max_tries = 200 * std::uint64_t{count} + 1000;
  for (std::uint64_t tries = 0; voxels.size() < count && tries < max_tries; ++tries) {
    const Voxel& from = voxels[rng.below(voxels.size())];
    const int* d = kStep[rng.below(6)];
    const Voxel v{from[0] + d[0], from[1] + d[1], from[2] + d[2]};
    if (occupied.count(v)) continue;
    bool ok = true;
    for (int corner = 0; corner < 8 && ok; ++corner) {
      // The block around lattice point v + (corner bits): cells point - 1 + b.
      const Voxel p{v[0] + (corner & 1), v[1] + (corner >> 1 & 1), v[2] + (corner >> 2 & 1)};
      unsigned bits = 0;
      for (unsigned b = 0; b < 8; ++b) {
        const Voxel c{p[0] - 1 + static_cast<int>(b & 1), p[1] - 1 + static_cast<int>(b >> 1 & 1),
                      p[2] - 1 + static_cast<int>(b >> 2 & 1)};
        if (c == v || occupied.count(c)) bits |= 1u << b;
      }
      ok = block_is_manifold(bits) && block_is_paddable(bits);
    }
    if (!ok) continue;
    occupied.insert(v);
    voxels.push_back(v);
  }
  return voxels;
}

HexMesh make_polycube(const std::vector<Voxel>& voxels, std::uint32_t n) {
  if (n == 0) throw UsageError("polycube subdivision must be positive");
  if (voxels.empty()) throw UsageError("polycube needs at least one voxel");
  std::vector<Voxel> sorted = voxels;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    throw UsageError("polycube voxel list has a duplicate");
  }
  // Lattice points as packed keys (z, y, x) shifted to be non-negative.
  const std::int64_t bias = std::int64_t{1} << 20;
  auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(((z + bias) << 42) | ((y + bias) << 21) | (x + bias));
  };
  for (const Voxel& v : voxels) {
    for (auto c : v) {
      if (std::abs(std::int64_t{c}) * n > (bias >> 1)) throw UsageError("polycube voxel out of range");
    }
  }
  const std::int64_t N = n;
  std::vector<std::uint64_t> keys;
  keys.reserve(voxels.size() * (n + 1) * (n + 1) * (n + 1));
  for (const Voxel& v : voxels) {
    for (std::int64_t k = 0; k <= N; ++k)
      for (std::int64_t j = 0; j <= N; ++j)
        for (std::int64_t i = 0; i <= N; ++i) keys.push_back(key(v[0] * N + i, v[1] * N + j, v[2] * N + k));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  HexMesh m;
  m.coords.reserve(3 * keys.size());
  const std::uint64_t mask = (std::uint64_t{1} << 21) - 1;
  for (std::uint64_t k : keys) {
    const double x = static_cast<double>(static_cast<std::int64_t>(k & mask) - bias) / static_cast<double>(N);
    const double y = static_cast<double>(static_cast<std::int64_t>((k >> 21) & mask) - bias) / static_cast<double>(N);
    const double z = static_cast<double>(static_cast<std::int64_t>(k >> 42) - bias) / static_cast<double>(N);
    m.add_vertex(x, y, z);
  }
  auto id = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint32_t>(std::lower_bound(keys.begin(), keys.end(), key(x, y, z)) - keys.begin());
  };
  for (const Voxel& v : voxels) {
    for (std::int64_t k = 0; k < N; ++k)
      for (std::int64_t j = 0; j < N; ++j)
        for (std::int64_t i = 0; i < N; ++i) {
          const std::int64_t x = v[0] * N + i, y = v[1] * N + j, z = v[2] * N + k;
          m.add_hex({id(x, y, z), id(x + 1, y, z), id(x + 1, y + 1, z), id(x, y + 1, z), id(x, y, z + 1),
                     id(x + 1, y, z + 1), id(x + 1, y + 1, z + 1), id(x, y + 1, z + 1)});
        }
  }
  return m;
}

}  // namespace hexproof::generators
