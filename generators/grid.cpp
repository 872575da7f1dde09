#include "generators/grid.h"

#include <stdexcept>

namespace hexproof {

HexMesh make_grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz) {
  if (nx == 0 || ny == 0 || nz == 0) throw std::invalid_argument("grid sizes must be positive");
  const std::size_t hexes = std::size_t{nx} * ny * nz;
  const std::size_t verts = std::size_t{nx + 1} * (ny + 1) * (nz + 1);
  if (hexes > kMaxHexes || verts > kMaxVertices) throw std::invalid_argument("grid too large");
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

}  // namespace hexproof
