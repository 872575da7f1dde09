// Small 3-vector arithmetic for the geometric measures (feature angles, sheet quality) and the
// generators' vertex moves (cutting).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::detail::vec3 {

using Vec = std::array<double, 3>;

inline Vec sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
inline Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec operator*(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
// a / |a|, or zero for the zero vector.
inline Vec unit(const Vec& a) {
  const double len = norm(a);
  return len > 0 ? (1.0 / len) * a : Vec{0, 0, 0};
}
// Point v of a flat x, y, z coordinate array.
inline Vec at(const std::vector<double>& coords, std::uint32_t v) {
  return {coords[3 * std::size_t{v}], coords[3 * std::size_t{v} + 1], coords[3 * std::size_t{v} + 2]};
}

// Angle in degrees between two vectors, 0..180; -1 when either is zero or not finite.
inline double angle_deg(const Vec& a, const Vec& b) {
  const double la = norm(a), lb = norm(b);
  if (!(la > 0) || !(lb > 0) || !std::isfinite(la) || !std::isfinite(lb)) return -1;
  const double c = std::clamp(dot(a, b) / (la * lb), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

}  // namespace hexproof::detail::vec3
