#include "generators/slit.h"

#include <stdexcept>

#include "generators/grid.h"

namespace hexproof::generators {

HexMesh make_slit_grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz, std::uint32_t at, std::uint32_t depth) {
  if (at == 0 || at >= nx) throw std::invalid_argument("slit: the plane x = at must cut the grid (0 < at < nx)");
  if (depth < 2 || depth > ny) throw std::invalid_argument("slit: the depth must be between 2 and ny");
  HexMesh m = make_grid(nx, ny, nz);
  const std::size_t grid_vertices = m.vertex_count();
  auto id = [&](std::size_t i, std::size_t j, std::size_t k) {
    return i + (nx + std::size_t{1}) * (j + (ny + std::size_t{1}) * k);
  };
  // copy[j-1 + (depth-1)*k]: the new id of plane vertex (at, j, k).
  std::vector<std::uint32_t> copy;
  for (std::uint32_t k = 0; k <= nz; ++k) {
    for (std::uint32_t j = 1; j < depth; ++j) {
      const Point3 p = m.point(VertexId(static_cast<std::uint32_t>(id(at, j, k))));
      copy.push_back(static_cast<std::uint32_t>(m.vertex_count()));
      m.add_vertex(p.x, p.y, p.z);
    }
  }
  for (std::uint32_t k = 0; k < nz; ++k) {
    for (std::uint32_t j = 0; j < depth; ++j) {
      std::uint32_t* h = &m.hex_vertices[8 * (at + std::size_t{nx} * (j + std::size_t{ny} * k))];
      for (int c = 0; c < 8; ++c) {
        const std::size_t v = h[c];
        if (v >= grid_vertices) continue;
        const std::size_t i = v % (nx + 1), jj = (v / (nx + 1)) % (ny + 1), kk = v / ((nx + 1) * std::size_t{ny + 1});
        if (i == at && jj > 0 && jj < depth) h[c] = copy[(jj - 1) + (depth - 1) * kk];
      }
    }
  }
  return m;
}

}  // namespace hexproof::generators
