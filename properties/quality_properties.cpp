#include "properties/quality_properties.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "validators/geometric_checks.h"

using namespace hexproof::validators;

namespace hexproof::properties {
namespace {

// Reference-cube coordinate `axis` (0 x, 1 y, 2 z) of corner c, read off the picture in
// reference/mesh/reference_cell.h: x = 1 at 1, 2, 5, 6; y = 1 at 2, 3, 6, 7; z = 1 at 4..7.
int cube_coordinate(int c, int axis) {
  if (axis == 2) return c >= 4 ? 1 : 0;
  const int q = c % 4;
  return axis == 0 ? (q == 1 || q == 2 ? 1 : 0) : (q >= 2 ? 1 : 0);
}

// The corner one step from c along `axis` (the only corner differing from c there alone).
int step_along(int c, int axis) {
  for (int n = 0; n < 8; ++n) {
    bool only_axis = cube_coordinate(n, axis) != cube_coordinate(c, axis);
    for (int other = 0; other < 3; ++other) {
      if (other != axis && cube_coordinate(n, other) != cube_coordinate(c, other)) only_axis = false;
    }
    if (only_axis) return n;
  }
  return c;  // not reached: every corner has a neighbour along each axis
}

using Column = std::array<double, 3>;

Column unit(Column v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n == 0) return {0, 0, 0};
  return {v[0] / n, v[1] / n, v[2] / n};
}

double det3(const Column& a, const Column& b, const Column& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

Column difference(const Point3& to, const Point3& from, double sign) {
  return {sign * (to.x - from.x), sign * (to.y - from.y), sign * (to.z - from.z)};
}

}  // namespace

std::array<double, 9> scaled_jacobian_terms(const std::array<Point3, 8>& p) {
  std::array<double, 9> terms{};
  for (int c = 0; c < 8; ++c) {
    std::array<Column, 3> columns{};
    for (int axis = 0; axis < 3; ++axis) {
      const int n = step_along(c, axis);
      // d/d(axis): towards the neighbour when it lies further along the axis, else away from it.
      const double sign = cube_coordinate(n, axis) > cube_coordinate(c, axis) ? 1.0 : -1.0;
      columns[static_cast<std::size_t>(axis)] = unit(difference(p[static_cast<std::size_t>(n)], p[static_cast<std::size_t>(c)], sign));
    }
    terms[static_cast<std::size_t>(c)] = det3(columns[0], columns[1], columns[2]);
  }
  // Centre: each axis is the sum of the four edges along it, from the low to the high end.
  std::array<Column, 3> axes{};
  for (int c = 0; c < 8; ++c) {
    for (int axis = 0; axis < 3; ++axis) {
      if (cube_coordinate(c, axis) != 0) continue;
      const Column d = difference(p[static_cast<std::size_t>(step_along(c, axis))], p[static_cast<std::size_t>(c)], 1.0);
      for (std::size_t i = 0; i < 3; ++i) axes[static_cast<std::size_t>(axis)][i] += d[i];
    }
  }
  terms[8] = det3(unit(axes[0]), unit(axes[1]), unit(axes[2]));
  return terms;
}

double scaled_jacobian_recomputed_for(const std::array<Point3, 8>& p) {
  const std::array<double, 9> terms = scaled_jacobian_terms(p);
  return *std::min_element(terms.begin(), terms.end());
}

std::string scaled_jacobian_recomputed(const HexMesh& mesh, double tolerance) {
  for (std::size_t h = 0; h < mesh.hex_count(); ++h) {
    const HexId id(static_cast<std::uint32_t>(h));
    const std::array<Point3, 8> p = hex_points(mesh, id);
    const HexGeometry g = hex_geometry(p);
    const auto flat = [&](int c) { return std::abs(g.corner_jacobian[static_cast<std::size_t>(c)]) < 1e-12; };
    bool near_flat = false;
    for (int c = 0; c < 8; ++c) near_flat |= flat(c);
    if (near_flat) continue;  // the exact and the floating-point sign may disagree there
    const double mine = scaled_jacobian_recomputed_for(p);
    if (!(std::abs(mine - g.scaled_jacobian) <= tolerance)) {
      return "hex " + std::to_string(h) + ": scaled Jacobian " + std::to_string(g.scaled_jacobian) +
             ", recomputed corner by corner " + std::to_string(mine);
    }
  }
  return {};
}

}  // namespace hexproof::properties
