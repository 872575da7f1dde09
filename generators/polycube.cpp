#include "generators/polycube.h"

#include <algorithm>
#include <stdexcept>

namespace hexproof {

HexMesh make_polycube(const std::vector<Voxel>& voxels, std::uint32_t n) {
  if (n == 0) throw std::invalid_argument("polycube subdivision must be positive");
  if (voxels.empty()) throw std::invalid_argument("polycube needs at least one voxel");
  std::vector<Voxel> sorted = voxels;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    throw std::invalid_argument("polycube voxel list has a duplicate");
  }
  // Lattice points as packed keys (z, y, x) shifted to be non-negative.
  const std::int64_t bias = std::int64_t{1} << 20;
  auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(((z + bias) << 42) | ((y + bias) << 21) | (x + bias));
  };
  for (const Voxel& v : voxels) {
    for (auto c : v) {
      if (std::abs(std::int64_t{c}) * n > (bias >> 1)) throw std::invalid_argument("polycube voxel out of range");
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

}  // namespace hexproof
