#include "generators/grid.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::generators {

HexMesh make_grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz) {
  if (nx == 0 || ny == 0 || nz == 0) throw UsageError("grid sizes must be positive");
  const std::size_t hexes = std::size_t{nx} * ny * nz;
  const std::size_t verts = std::size_t{nx + 1} * (ny + 1) * (nz + 1);
  if (hexes > kMaxHexes || verts > kMaxVertices) throw UsageError("grid too large");
  HexMesh m;
  m.coords.reserve(3 * verts);
  m.hex_vertices.reserve(8 * hexes);
  for (std::uint32_t k = 0; k <= nz; ++k) {
    for (std::uint32_t j = 0; j <= ny; ++j) {
      for (std::uint32_t i = 0; i <= nx; ++i) m.add_vertex(i, j, k);
    }
  }
  auto id = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    return static_cast<std::uint32_t>(i + std::size_t{nx + 1} * (j + std::size_t{ny + 1} * k));
  };
  for (std::uint32_t k = 0; k < nz; ++k) {
    for (std::uint32_t j = 0; j < ny; ++j) {
      for (std::uint32_t i = 0; i < nx; ++i) {
        m.add_hex({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                   id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
      }
    }
  }
  return m;
}

HexMesh warp_grid(HexMesh grid, GridWarp warp) {
  const double k = 2 * std::numbers::pi / 8;  // one period every 8 cells
  for (std::size_t v = 0; v < grid.vertex_count(); ++v) {
    double* p = &grid.coords[3 * v];
    const double x = p[0], y = p[1], z = p[2];
    if (warp == GridWarp::kAffine) {
      p[0] = 1.2 * x + 0.3 * y;
      p[1] = y + 0.2 * z;
      p[2] = z;
    } else if (warp == GridWarp::kSmooth) {
      p[0] = x + 0.15 * std::sin(k * y) * std::cos(k * z);
      p[1] = y + 0.15 * std::sin(k * z) * std::cos(k * x);
      p[2] = z + 0.15 * std::sin(k * x) * std::cos(k * y);
    }
  }
  return grid;
}

}  // namespace hexproof::generators
