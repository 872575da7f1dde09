#include "generators/revolve.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::generators {

HexMesh revolve_square(std::uint32_t m, std::uint32_t steps, std::uint32_t quarter_turns, double r0) {
  if (m == 0 || steps < 3) throw UsageError("revolve needs m >= 1 and at least 3 steps");
  if (r0 <= 0.5) throw UsageError("revolve needs the cross-section clear of the axis");
  const std::uint32_t side = m + 1, per_layer = side * side;
  HexMesh mesh;
  for (std::uint32_t s = 0; s < steps; ++s) {
    const double angle = 2 * std::numbers::pi * s / steps;
    const double twist = quarter_turns * (std::numbers::pi / 2) * s / steps;
    for (std::uint32_t j = 0; j < side; ++j) {
      for (std::uint32_t i = 0; i < side; ++i) {
        const double u = static_cast<double>(i) / m - 0.5, v = static_cast<double>(j) / m - 0.5;
        const double r = r0 + 0.5 + u * std::cos(twist) - v * std::sin(twist);
        const double z = u * std::sin(twist) + v * std::cos(twist);
        mesh.add_vertex(r * std::cos(angle), r * std::sin(angle), z);
      }
    }
  }
  // Grid point (i, j) of layer `steps` is point R^q (i, j) of layer 0, R(i, j) = (m - j, i).
  auto id = [&](std::uint32_t s, std::uint32_t i, std::uint32_t j) {
    if (s == steps) {
      for (std::uint32_t q = 0; q < quarter_turns % 4; ++q) {
        const std::uint32_t ni = m - j, nj = i;
        i = ni;
        j = nj;
      }
      s = 0;
    }
    return s * per_layer + j * side + i;
  };
  for (std::uint32_t s = 0; s < steps; ++s) {
    for (std::uint32_t j = 0; j < m; ++j) {
      for (std::uint32_t i = 0; i < m; ++i) {
        mesh.add_hex({id(s, i, j), id(s, i + 1, j), id(s + 1, i + 1, j), id(s + 1, i, j), id(s, i, j + 1),
                      id(s, i + 1, j + 1), id(s + 1, i + 1, j + 1), id(s + 1, i, j + 1)});
      }
    }
  }
  return mesh;
}

}  // namespace hexproof::generators
