#include "generators/extrude.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::generators {

HexMesh extrude(const QuadMesh2& base, std::uint32_t layers, double height) {
  if (layers == 0) throw UsageError("extrude needs at least one layer");
  const auto np = static_cast<std::uint32_t>(base.xy.size() / 2);
  HexMesh m;
  for (std::uint32_t l = 0; l <= layers; ++l) {
    for (std::uint32_t p = 0; p < np; ++p) m.add_vertex(base.xy[2 * p], base.xy[2 * p + 1], l * height);
  }
  for (std::uint32_t l = 0; l < layers; ++l) {
    for (const auto& q : base.quads) {
      const std::uint32_t b = l * np, t = (l + 1) * np;
      m.add_hex({b + q[0], b + q[1], b + q[2], b + q[3], t + q[0], t + q[1], t + q[2], t + q[3]});
    }
  }
  return m;
}

QuadMesh2 polygon_fan(std::uint32_t k) {
  if (k < 3) throw UsageError("polygon fan needs k >= 3");
  QuadMesh2 m;
  // Point ids: 0 = centre, 1..k = corners P_i, k+1..2k = midpoints M_i of P_i P_{i+1}.
  m.xy = {0.0, 0.0};
  for (std::uint32_t i = 0; i < k; ++i) {
    const double a = 2 * std::numbers::pi * i / k;
    m.xy.push_back(std::cos(a));
    m.xy.push_back(std::sin(a));
  }
  for (std::uint32_t i = 0; i < k; ++i) {
    const std::uint32_t j = (i + 1) % k;
    m.xy.push_back(0.5 * (m.xy[2 * (1 + i)] + m.xy[2 * (1 + j)]));
    m.xy.push_back(0.5 * (m.xy[2 * (1 + i) + 1] + m.xy[2 * (1 + j) + 1]));
  }
  for (std::uint32_t i = 0; i < k; ++i) {
    const std::uint32_t before = 1 + k + (i + k - 1) % k, after = 1 + k + i;
    m.quads.push_back({0, before, 1 + i, after});
  }
  return m;
}

}  // namespace hexproof::generators
