#include "generators/octree_templates.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

struct P3 {
  double x, y, z;
};
struct P2 {
  double a, b;
};

// Corner c of the reference cell in sixths (bit pattern of reference_cell.h: 0..3 bottom
// counter-clockwise, 4..7 above them).
constexpr std::array<std::array<int, 3>, 8> kCorner{
    {{0, 0, 0}, {6, 0, 0}, {6, 6, 0}, {0, 6, 0}, {0, 0, 6}, {6, 0, 6}, {6, 6, 6}, {0, 6, 6}}};

std::uint8_t sixth(double v) {
  const double r = std::round(v);
  if (std::abs(v - r) > 1e-9 || r < 0 || r > 6) throw InternalError("octree template point off the lattice");
  return static_cast<std::uint8_t>(r);
}

// Signed volume-like determinant of a hex's trilinear map at its centre: the sign tells the
// orientation of a convex hex.
double centre_determinant(const std::array<P3, 8>& p) {
  // Corners in parameter order q[a + 2b + 4c] -> reference numbering.
  auto d = [&](int u, int v) { return P3{p[v].x - p[u].x, p[v].y - p[u].y, p[v].z - p[u].z}; };
  auto add = [](P3 a, P3 b) { return P3{a.x + b.x, a.y + b.y, a.z + b.z}; };
  // Average edge vectors along each parameter direction.
  const P3 ex = add(add(d(0, 1), d(3, 2)), add(d(4, 5), d(7, 6)));
  const P3 ey = add(add(d(0, 3), d(1, 2)), add(d(4, 7), d(5, 6)));
  const P3 ez = add(add(d(0, 4), d(1, 5)), add(d(2, 6), d(3, 7)));
  return ex.x * (ey.y * ez.z - ey.z * ez.y) - ex.y * (ey.x * ez.z - ey.z * ez.x) + ex.z * (ey.x * ez.y - ey.y * ez.x);
}

// Appends the hex with corners f(a, b, c), a, b, c in {0, 1}, turned over (c swapped) when it
// comes out negatively oriented.
template <class F>
void add_hex(std::vector<TemplateHex>& out, F f) {
  static constexpr int kParam[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                       {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::array<P3, 8> p{};
  for (int i = 0; i < 8; ++i) p[i] = f(kParam[i][0], kParam[i][1], kParam[i][2]);
  if (centre_determinant(p) < 0) {
    for (int i = 0; i < 4; ++i) std::swap(p[i], p[i + 4]);
  }
  TemplateHex h{};
  for (int i = 0; i < 8; ++i) h[i] = {sixth(p[i].x), sixth(p[i].y), sixth(p[i].z)};
  out.push_back(h);
}

// A 2D pattern in (x, s): x in sixths along the prism's axis, s in [0, 1] across it.
using Quad = std::array<P2, 4>;
const std::vector<Quad> kWholePattern = {{{{0, 0}, {6, 0}, {6, 1}, {0, 1}}}};
const std::vector<Quad> kThirdsPattern = {
    {{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}, {{{2, 0}, {4, 0}, {4, 1}, {2, 1}}}, {{{4, 0}, {6, 0}, {6, 1}, {4, 1}}}};
// Three segments at s = 0 merged into one at s = 1: the upper part of the 2D edge pattern.
const std::vector<Quad> kThreeToOnePattern = {{{{0, 0}, {2, 0}, {2, 0.5}, {0, 1}}},
                                              {{{2, 0}, {4, 0}, {4, 0.5}, {2, 0.5}}},
                                              {{{4, 0}, {6, 0}, {6, 1}, {4, 0.5}}},
                                              {{{2, 0.5}, {4, 0.5}, {6, 1}, {0, 1}}}};

// A prism along x over the cross-section quad with corners c[s][t] in (y, z): the pattern is
// drawn on every cross-section line t = const and extruded from t = 0 to t = 1.
void add_prism(std::vector<TemplateHex>& out, const std::vector<Quad>& pattern, P2 c00, P2 c10, P2 c01, P2 c11) {
  auto section = [&](double s, double t) {
    return P2{(1 - s) * (1 - t) * c00.a + s * (1 - t) * c10.a + (1 - s) * t * c01.a + s * t * c11.a,
              (1 - s) * (1 - t) * c00.b + s * (1 - t) * c10.b + (1 - s) * t * c01.b + s * t * c11.b};
  };
  for (const Quad& q : pattern) {
    add_hex(out, [&](int a, int b, int c) {
      const P2& corner = q[a + b == 0 ? 0 : (b == 0 ? 1 : (a == 1 ? 2 : 3))];
      const P2 yz = section(corner.b, c);
      return P3{corner.a, yz.a, yz.b};
    });
  }
}

// Marked corner 0: a third-size cube there and, over each of its three inner faces, a frustum
// reaching the opposite faces of the cell.
std::vector<TemplateHex> corner_template() {
  std::vector<TemplateHex> out;
  add_hex(out, [](int a, int b, int c) { return P3{2.0 * a, 2.0 * b, 2.0 * c}; });
  add_hex(out, [](int a, int b, int c) { return a ? P3{6, 6.0 * b, 6.0 * c} : P3{2, 2.0 * b, 2.0 * c}; });
  add_hex(out, [](int a, int b, int c) { return b ? P3{6.0 * a, 6, 6.0 * c} : P3{2.0 * a, 2, 2.0 * c}; });
  add_hex(out, [](int a, int b, int c) { return c ? P3{6.0 * a, 6.0 * b, 6} : P3{2.0 * a, 2.0 * b, 2}; });
  return out;
}

// Marked edge 0-1 (along x at y = z = 0): the corner pattern of the cross-section (y, z)
// extruded along x, with the corner square cut in three and the two other quads carrying the
// three-to-one pattern, so that the faces y = 0 and z = 0 show the 2D edge pattern.
std::vector<TemplateHex> edge_template() {
  std::vector<TemplateHex> out;
  add_prism(out, kThirdsPattern, {0, 0}, {0, 2}, {2, 0}, {2, 2});
  add_prism(out, kThreeToOnePattern, {2, 0}, {6, 0}, {2, 2}, {6, 6});
  add_prism(out, kThreeToOnePattern, {0, 2}, {0, 6}, {2, 2}, {6, 6});
  return out;
}

// Marked face 0-1-2-3 (z = 0): the 2D edge pattern of the cross-section (y, z) extruded along
// x, its three bottom squares cut in three (the 3 x 3 grid on z = 0), the three quads above
// them carrying the three-to-one pattern, and the top quad whole.
std::vector<TemplateHex> face_template() {
  std::vector<TemplateHex> out;
  for (double y : {0.0, 2.0, 4.0}) add_prism(out, kThirdsPattern, {y, 0}, {y, 2}, {y + 2, 0}, {y + 2, 2});
  add_prism(out, kThreeToOnePattern, {0, 2}, {0, 6}, {2, 2}, {2, 4});  // left, from y = 0 inwards
  add_prism(out, kThreeToOnePattern, {2, 2}, {2, 4}, {4, 2}, {4, 4});  // middle
  add_prism(out, kThreeToOnePattern, {4, 2}, {4, 4}, {6, 2}, {6, 6});  // right, out to y = 6
  add_prism(out, kWholePattern, {2, 4}, {0, 6}, {4, 4}, {6, 6});       // top
  return out;
}

// The 24 rotations of the cell, as signed permutation matrices with determinant +1.
std::vector<std::array<std::array<int, 3>, 3>> rotations() {
  std::vector<std::array<std::array<int, 3>, 3>> out;
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int p = 0; p < 6; ++p) {
    for (int signs = 0; signs < 8; ++signs) {
      std::array<std::array<int, 3>, 3> m{};
      for (int r = 0; r < 3; ++r) m[r][kPerm[p][r]] = (signs >> r & 1) ? -1 : 1;
      const int det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      if (det == 1) out.push_back(m);
    }
  }
  return out;
}

SixthPoint rotate(const std::array<std::array<int, 3>, 3>& m, const std::array<int, 3>& p) {
  SixthPoint q{};
  for (int r = 0; r < 3; ++r) {
    int v = 0;
    for (int c = 0; c < 3; ++c) v += m[r][c] * (2 * p[c] - 6);  // about the centre, doubled
    q[r] = static_cast<std::uint8_t>((v + 6) / 2);
  }
  return q;
}

int corner_index(const SixthPoint& p) {
  for (int c = 0; c < 8; ++c) {
    if (kCorner[c][0] == p[0] && kCorner[c][1] == p[1] && kCorner[c][2] == p[2]) return c;
  }
  throw InternalError("octree template: a rotated corner is not a corner");
}

struct Table {
  std::array<TemplateKind, 256> kind{};
  std::array<std::vector<TemplateHex>, 256> hexes;
};

// Every rotation of every template, filed under the corners it marks (the first rotation to
// reach a mask wins, so the table is the same on every run).
const Table& table() {
  static const Table t = [] {
    Table out;
    out.kind.fill(TemplateKind::kRefine);
    out.kind[0] = TemplateKind::kWhole;
    add_hex(out.hexes[0], [](int a, int b, int c) { return P3{6.0 * a, 6.0 * b, 6.0 * c}; });
    const std::pair<TemplateKind, std::vector<TemplateHex>> canonical[] = {{TemplateKind::kCorner, corner_template()},
                                                                           {TemplateKind::kEdge, edge_template()},
                                                                           {TemplateKind::kFace, face_template()}};
    const std::uint8_t marks[] = {0b1, 0b11, 0b1111};
    for (const auto& m : rotations()) {
      for (int k = 0; k < 3; ++k) {
        std::uint8_t mask = 0;
        for (int c = 0; c < 8; ++c) {
          if (marks[k] >> c & 1) mask |= static_cast<std::uint8_t>(1u << corner_index(rotate(m, kCorner[c])));
        }
        if (out.kind[mask] != TemplateKind::kRefine) continue;
        out.kind[mask] = canonical[k].first;
        for (const TemplateHex& h : canonical[k].second) {
          TemplateHex r{};
          for (int i = 0; i < 8; ++i) r[i] = rotate(m, {h[i][0], h[i][1], h[i][2]});
          out.hexes[mask].push_back(r);
        }
      }
    }
    return out;
  }();
  return t;
}

}  // namespace

CellTemplate cell_template(std::uint8_t marked_corners) {
  const Table& t = table();
  return {t.kind[marked_corners], t.hexes[marked_corners]};
}

std::size_t template_hex_count(TemplateKind kind) {
  switch (kind) {
    case TemplateKind::kWhole:
      return 1;
    case TemplateKind::kCorner:
      return 4;
    case TemplateKind::kEdge:
      return 11;
    case TemplateKind::kFace:
      return 22;
    case TemplateKind::kRefine:
      return 0;
  }
  return 0;
}

}  // namespace hexproof::generators
