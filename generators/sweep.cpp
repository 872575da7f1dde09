#include "generators/sweep.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "generators/extrude.h"
#include "reference/mesh/errors.h"
#include "validators/geometric_checks.h"

using namespace hexproof::validators;

namespace hexproof::generators {
namespace {

using u32 = std::uint32_t;
using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

Vec point(const QuadSurface& s, u32 p) { return {s.points[3 * p], s.points[3 * p + 1], s.points[3 * p + 2]}; }

// Twice the area vector of a quad (the cross product of its diagonals): its normal by the
// right-hand rule, for planar and non-planar quads alike.
Vec area_vector(const QuadSurface& s, const std::array<u32, 4>& q) {
  return cross(sub(point(s, q[2]), point(s, q[0])), sub(point(s, q[3]), point(s, q[1])));
}

Vec centroid(const QuadSurface& s, const std::array<u32, 4>& q) {
  Vec c{0, 0, 0};
  for (u32 v : q) {
    for (int k = 0; k < 3; ++k) c[k] += s.points[3 * v + k] / 4;
  }
  return c;
}

// Rotation of p by `angle` about the line through c along the unit vector k (Rodrigues).
Vec rotate(const Vec& p, const Vec& c, const Vec& k, double angle) {
  const Vec v = sub(p, c);
  const double cs = std::cos(angle), sn = std::sin(angle), kv = dot(k, v);
  const Vec kxv = cross(k, v);
  Vec out{};
  for (int i = 0; i < 3; ++i) out[i] = c[i] + v[i] * cs + kxv[i] * sn + k[i] * kv * (1 - cs);
  return out;
}

// Orients every connected part of the surface consistently (breadth first from its smallest
// quad), reversing quads as needed; throws when an edge has more than two quads or a part is
// not orientable. Returns the part of each quad.
std::vector<u32> orient_consistently(QuadSurface& s) {
  const std::size_t nq = s.quads.size();
  struct Use {
    u32 lo, hi, quad;
    bool forward;  // the quad runs lo -> hi
  };
  std::vector<Use> uses;
  uses.reserve(4 * nq);
  for (u32 q = 0; q < nq; ++q) {
    for (int k = 0; k < 4; ++k) {
      const u32 a = s.quads[q][k], b = s.quads[q][(k + 1) % 4];
      uses.push_back({std::min(a, b), std::max(a, b), q, a < b});
    }
  }
  std::sort(uses.begin(), uses.end(),
            [](const Use& x, const Use& y) { return std::tie(x.lo, x.hi, x.quad) < std::tie(y.lo, y.hi, y.quad); });
  // Neighbour lists in CSR form: (quad, other quad, same direction?) per shared edge.
  std::vector<u32> offsets(nq + 1, 0);
  std::vector<std::tuple<u32, u32, bool>> links;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    if (j - i > 2) {
      throw InputError("sweep: the edge " + std::to_string(uses[i].lo) + "-" + std::to_string(uses[i].hi) +
                                  " has more than two quads: the surface is not a manifold");
    }
    if (j - i == 2) {
      if (uses[i].quad == uses[i + 1].quad) {
        throw InputError("sweep: quad " + std::to_string(uses[i].quad) + " uses an edge twice");
      }
      const bool same = uses[i].forward == uses[i + 1].forward;
      links.emplace_back(uses[i].quad, uses[i + 1].quad, same);
      links.emplace_back(uses[i + 1].quad, uses[i].quad, same);
    }
    i = j;
  }
  std::sort(links.begin(), links.end());
  for (const auto& l : links) ++offsets[std::get<0>(l) + 1];
  for (std::size_t q = 0; q < nq; ++q) offsets[q + 1] += offsets[q];
  const u32 kUnset = 0xFFFFFFFFu;
  std::vector<u32> part(nq, kUnset);
  std::vector<std::uint8_t> flip(nq, 0);
  std::vector<u32> queue;
  u32 parts = 0;
  for (u32 start = 0; start < nq; ++start) {
    if (part[start] != kUnset) continue;
    part[start] = parts;
    queue.assign(1, start);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const u32 q = queue[head];
      for (u32 i = offsets[q]; i < offsets[q + 1]; ++i) {
        const auto& [from, to, same] = links[i];
        // Two quads running an edge the same way disagree unless exactly one is reversed.
        const std::uint8_t want = static_cast<std::uint8_t>(flip[q] ^ (same ? 1 : 0));
        if (part[to] == kUnset) {
          part[to] = parts;
          flip[to] = want;
          queue.push_back(to);
        } else if (flip[to] != want) {
          throw InputError("sweep: the quad surface is not orientable (quads " + std::to_string(from) +
                                      " and " + std::to_string(to) + ")");
        }
      }
    }
    ++parts;
  }
  for (u32 q = 0; q < nq; ++q) {
    if (flip[q]) std::swap(s.quads[q][1], s.quads[q][3]);
  }
  return part;
}

// For a closed revolution: the point each point of the cross-section lands on after the total
// twist, or throws when the twisted cross-section is not the cross-section again.
std::vector<u32> twist_symmetry(const QuadSurface& s, const Vec& c, const Vec& axis, double total) {
  const u32 np = static_cast<u32>(s.points.size() / 3);
  std::vector<u32> image(np);
  const double turns = total / (2 * std::numbers::pi);
  if (std::abs(turns - std::round(turns)) < 1e-9) {
    for (u32 p = 0; p < np; ++p) image[p] = p;
    return image;
  }
  double extent = 0;
  for (u32 p = 0; p < np; ++p) extent = std::max(extent, norm(sub(point(s, p), c)));
  const double tol = 1e-6 * std::max(extent, 1e-300);
  std::vector<u32> by_x(np);
  for (u32 p = 0; p < np; ++p) by_x[p] = p;
  std::sort(by_x.begin(), by_x.end(),
            [&](u32 a, u32 b) { return std::tie(s.points[3 * a], a) < std::tie(s.points[3 * b], b); });
  for (u32 p = 0; p < np; ++p) {
    const Vec r = rotate(point(s, p), c, axis, total);
    auto it =
        std::lower_bound(by_x.begin(), by_x.end(), r[0] - tol, [&](u32 a, double x) { return s.points[3 * a] < x; });
    u32 found = 0xFFFFFFFFu;
    for (; it != by_x.end() && s.points[3 * *it] <= r[0] + tol; ++it) {
      if (norm(sub(point(s, *it), r)) <= tol) found = *it;
    }
    if (found == 0xFFFFFFFFu) {
      throw UsageError(
          "sweep: the total twist of a closed revolution must map the cross-section onto "
          "itself (point " +
          std::to_string(p) + " lands on no point)");
    }
    image[p] = found;
  }
  std::vector<std::array<u32, 4>> keys(s.quads);
  for (auto& k : keys) std::sort(k.begin(), k.end());
  std::sort(keys.begin(), keys.end());
  for (std::size_t q = 0; q < s.quads.size(); ++q) {
    std::array<u32, 4> k{};
    for (int i = 0; i < 4; ++i) k[i] = image[s.quads[q][i]];
    std::sort(k.begin(), k.end());
    if (!std::binary_search(keys.begin(), keys.end(), k)) {
      throw UsageError("sweep: the total twist of a closed revolution maps quad " + std::to_string(q) +
                                  " onto no quad of the cross-section");
    }
  }
  return image;
}

QuadSurface from_plane(const QuadMesh2& m) {
  QuadSurface s;
  for (std::size_t p = 0; p < m.xy.size() / 2; ++p)
    s.points.insert(s.points.end(), {m.xy[2 * p], m.xy[2 * p + 1], 0.0});
  s.quads = m.quads;
  return s;
}

QuadSurface square_quads(u32 m) {
  QuadMesh2 g;
  for (u32 j = 0; j <= m; ++j) {
    for (u32 i = 0; i <= m; ++i) {
      g.xy.push_back(static_cast<double>(i) / m - 0.5);
      g.xy.push_back(static_cast<double>(j) / m - 0.5);
    }
  }
  for (u32 j = 0; j < m; ++j) {
    for (u32 i = 0; i < m; ++i) {
      const u32 a = j * (m + 1) + i;
      g.quads.push_back({a, a + 1, a + m + 2, a + m + 1});
    }
  }
  return from_plane(g);
}

// The O-grid disk: an n x n square block of half-width 0.5, and r rings blending its boundary
// (walked counter-clockwise) radially onto the unit circle.
QuadSurface disk_quads(u32 n) {
  QuadSurface s = square_quads(n);
  const u32 side = n + 1, rings = std::max(1u, n / 2), around = 4 * n;
  // Square boundary points counter-clockwise from the corner (-0.5, -0.5).
  std::vector<u32> boundary;
  for (u32 i = 0; i < n; ++i) boundary.push_back(i);             // bottom, left to right
  for (u32 j = 0; j < n; ++j) boundary.push_back(j * side + n);  // right, upwards
  for (u32 i = n; i > 0; --i) boundary.push_back(n * side + i);  // top, right to left
  for (u32 j = n; j > 0; --j) boundary.push_back(j * side);      // left, downwards
  std::vector<u32> previous = boundary;
  for (u32 ring = 1; ring <= rings; ++ring) {
    const double t = static_cast<double>(ring) / rings;
    std::vector<u32> current(around);
    for (u32 k = 0; k < around; ++k) {
      const Vec p = point(s, boundary[k]);
      const double len = std::hypot(p[0], p[1]);
      current[k] = static_cast<u32>(s.points.size() / 3);
      s.points.insert(s.points.end(), {p[0] * (1 - t) + t * p[0] / len, p[1] * (1 - t) + t * p[1] / len, 0.0});
    }
    for (u32 k = 0; k < around; ++k) {
      const u32 next = (k + 1) % around;
      s.quads.push_back({previous[k], current[k], current[next], previous[next]});
    }
    previous = current;
  }
  return s;
}

QuadSurface annulus_quads(u32 n) {
  QuadSurface s;
  const u32 around = 4 * n;
  for (u32 k = 0; k < around; ++k) {
    const double a = 2 * std::numbers::pi * k / around;
    for (u32 i = 0; i <= n; ++i) {
      const double r = 0.5 + 0.5 * static_cast<double>(i) / n;
      s.points.insert(s.points.end(), {r * std::cos(a), r * std::sin(a), 0.0});
    }
  }
  auto id = [&](u32 k, u32 i) { return (k % around) * (n + 1) + i; };
  for (u32 k = 0; k < around; ++k) {
    for (u32 i = 0; i < n; ++i) s.quads.push_back({id(k, i), id(k, i + 1), id(k + 1, i + 1), id(k + 1, i)});
  }
  return s;
}

}  // namespace

QuadSurface builtin_quads(const std::string& name, std::uint32_t size) {
  if (name == "fan") {
    if (size < 3) throw UsageError("sweep: the fan needs at least 3 sides");
    return from_plane(polygon_fan(size));
  }
  if (size == 0) throw UsageError("sweep: the cross-section size must be positive");
  if (size > 4096) throw UsageError("sweep: the cross-section size is at most 4096");
  if (name == "square") return square_quads(size);
  if (name == "disk") return disk_quads(size);
  if (name == "annulus") return annulus_quads(size);
  throw UsageError("sweep: unknown cross-section '" + name + "' (square, disk, annulus or fan)");
}

QuadSurface place_for_revolve(QuadSurface surface, double radius) {
  for (std::size_t p = 0; p < surface.points.size() / 3; ++p) {
    const double x = surface.points[3 * p], y = surface.points[3 * p + 1], z = surface.points[3 * p + 2];
    surface.points[3 * p] = radius + x;
    surface.points[3 * p + 1] = -z;
    surface.points[3 * p + 2] = y;
  }
  return surface;
}

HexMesh sweep(const QuadSurface& base, const SweepOptions& o) {
  QuadSurface s = base;
  const u32 np = static_cast<u32>(s.points.size() / 3);
  const std::size_t nq = s.quads.size();
  if (nq == 0) throw InputError("sweep: the cross-section has no quad");
  for (std::size_t q = 0; q < nq; ++q) {
    for (int i = 0; i < 4; ++i) {
      if (s.quads[q][i] >= np)
        throw InputError("sweep: quad " + std::to_string(q) + " uses a missing point");
      for (int j = 0; j < i; ++j) {
        if (s.quads[q][i] == s.quads[q][j])
          throw InputError("sweep: quad " + std::to_string(q) + " repeats a point");
      }
    }
  }
  for (double x : s.points) {
    if (!std::isfinite(x)) throw InputError("sweep: a point is not finite");
  }
  if (o.layers == 0) throw UsageError("sweep: at least one layer is needed");
  const bool closed = o.revolve && std::abs(o.angle_degrees - 360) < 1e-9;
  if (o.revolve && !(o.angle_degrees > 0 && o.angle_degrees <= 360 + 1e-9))
    throw UsageError("sweep: the revolution angle must be in (0, 360] degrees");
  if (closed && o.layers < 3) throw UsageError("sweep: a closed revolution needs at least 3 steps");
  if (!o.revolve && !(o.height > 0)) throw UsageError("sweep: the height must be positive");
  if (!std::isfinite(o.twist_degrees)) throw UsageError("sweep: the twist must be finite");
  const std::vector<u32> part = orient_consistently(s);
  const u32 parts = nq == 0 ? 0 : *std::max_element(part.begin(), part.end()) + 1;

  // Sweep velocity at a point: the direction for an extrusion, z x p for a revolution.
  Vec direction = o.direction;
  if (!o.revolve && norm(direction) == 0) {
    // The average normal, with each part first turned to agree with the largest one's side.
    Vec sum{0, 0, 0};
    for (std::size_t q = 0; q < nq; ++q) {
      const Vec a = area_vector(s, s.quads[q]);
      for (int k = 0; k < 3; ++k) sum[k] += a[k];
    }
    if (parts > 1) {
      // Parts are oriented independently: align each with the first part's average normal.
      std::vector<Vec> part_sum(parts, Vec{0, 0, 0});
      for (std::size_t q = 0; q < nq; ++q) {
        const Vec a = area_vector(s, s.quads[q]);
        for (int k = 0; k < 3; ++k) part_sum[part[q]][k] += a[k];
      }
      sum = {0, 0, 0};
      for (u32 p = 0; p < parts; ++p) {
        const double sign = dot(part_sum[p], part_sum[0]) < 0 ? -1 : 1;
        for (int k = 0; k < 3; ++k) sum[k] += sign * part_sum[p][k];
      }
    }
    direction = sum;
    if (norm(direction) < 1e-12) {
      throw InputError("sweep: the surface has no average normal (closed?); give a direction");
    }
  }
  if (!o.revolve) {
    const double n = norm(direction);
    if (!(n > 0) || !std::isfinite(n)) throw UsageError("sweep: the direction must be a non-zero vector");
    for (double& x : direction) x /= n;
  }
  auto velocity = [&](const Vec& p) -> Vec { return o.revolve ? Vec{-p[1], p[0], 0.0} : direction; };
  // Turn each part to face the sweep, then require every quad to face it.
  {
    std::vector<double> facing(parts, 0.0);
    for (std::size_t q = 0; q < nq; ++q)
      facing[part[q]] += dot(area_vector(s, s.quads[q]), velocity(centroid(s, s.quads[q])));
    for (std::size_t q = 0; q < nq; ++q) {
      if (facing[part[q]] < 0) std::swap(s.quads[q][1], s.quads[q][3]);
    }
    for (std::size_t q = 0; q < nq; ++q) {
      if (!(dot(area_vector(s, s.quads[q]), velocity(centroid(s, s.quads[q]))) > 0)) {
        throw InputError("sweep: quad " + std::to_string(q) +
                                    " does not face the sweep direction: the hexes would fold");
      }
    }
  }
  // The twist axis: through the centroid of the points, along the sweep velocity there.
  Vec c{0, 0, 0};
  for (u32 p = 0; p < np; ++p) {
    for (int k = 0; k < 3; ++k) c[k] += s.points[3 * p + k] / np;
  }
  Vec twist_axis = velocity(c);
  const double twist = o.twist_degrees * std::numbers::pi / 180;
  if (twist != 0) {
    const double n = norm(twist_axis);
    if (!(n > 0)) throw UsageError("sweep: the cross-section's centre is on the axis; cannot twist");
    for (double& x : twist_axis) x /= n;
  }
  const u32 vertex_layers = closed ? o.layers : o.layers + 1;
  if (std::size_t{vertex_layers} * np > kMaxVertices || std::size_t{o.layers} * nq > kMaxHexes)
    throw std::length_error("sweep: the result would exceed the id limits");
  const double step_angle = o.angle_degrees * std::numbers::pi / 180 / o.layers;
  HexMesh m;
  m.coords.reserve(3 * std::size_t{vertex_layers} * np);
  for (u32 l = 0; l < vertex_layers; ++l) {
    for (u32 p = 0; p < np; ++p) {
      Vec x = point(s, p);
      if (twist != 0) x = rotate(x, c, twist_axis, twist * l);
      if (o.revolve) {
        const double a = step_angle * l, cs = std::cos(a), sn = std::sin(a);
        x = {cs * x[0] - sn * x[1], sn * x[0] + cs * x[1], x[2]};
      } else {
        for (int k = 0; k < 3; ++k) x[k] += l * (o.height / o.layers) * direction[k];
      }
      m.add_vertex(x[0], x[1], x[2]);
    }
  }
  const std::vector<u32> image = closed ? twist_symmetry(s, c, twist_axis, twist * o.layers) : std::vector<u32>{};
  auto id = [&](u32 l, u32 p) { return closed && l == o.layers ? image[p] : l * np + p; };
  m.hex_vertices.reserve(8 * std::size_t{o.layers} * nq);
  for (u32 l = 0; l < o.layers; ++l) {
    for (const auto& q : s.quads) {
      m.add_hex({id(l, q[0]), id(l, q[1]), id(l, q[2]), id(l, q[3]), id(l + 1, q[0]), id(l + 1, q[1]), id(l + 1, q[2]),
                 id(l + 1, q[3])});
    }
  }
  for (std::size_t h = 0; h < m.hex_count(); ++h) {
    const double sj = hex_geometry(hex_points(m, HexId(static_cast<u32>(h)))).scaled_jacobian;
    if (!(sj > 0)) {
      throw InputError("sweep: hex " + std::to_string(h) + " would be inverted or flat (scaled Jacobian " +
                                  std::to_string(sj) + "): a non-convex or badly warped quad, or too much twist");
    }
  }
  return m;
}

}  // namespace hexproof::generators
