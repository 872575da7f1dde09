#include "generators/pillow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/grid.h"
#include "generators/shrink_set.h"
#include "generators/smooth.h"
#include "reference/dual/fine_dual.h"
#include "support/test_meshes.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

std::size_t sheet_count(const HexMesh& m) {
  const Topology t = Topology::build(m);
  return FineDual::build(t).sheet_count();
}

// Faces of shrink-set hexes that face the rest or the outside, counted hex by hex.
std::size_t shrink_boundary_quads(const HexMesh& m, const std::vector<std::uint8_t>& shrink) {
  const Topology t = Topology::build(m);
  std::size_t n = 0;
  for (std::uint32_t h = 0; h < m.hex_count(); ++h) {
    if (!shrink[h]) continue;
    for (int f = 0; f < 6; ++f) {
      const auto hf = t.face_halffaces(t.hex_face(HexId(h), f));
      bool inside_neighbour = false;
      for (const HalfFace& x : hf) inside_neighbour |= x.hex() != HexId(h) && shrink[x.hex().value];
      n += !inside_neighbour;
    }
  }
  return n;
}

void expect_one_new_sheet(const HexMesh& before, const std::vector<std::uint8_t>& shrink, const HexMesh& after) {
  EXPECT_EQ(after.hex_count(), before.hex_count() + shrink_boundary_quads(before, shrink));
  EXPECT_EQ(sheet_count(after), sheet_count(before) + 1);
  const Topology t = Topology::build(after);
  const ValidationReport r = validate(after, t);
  EXPECT_TRUE(r.valid()) << format_summary(r);
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
}

// A 2x2x2 block in the middle of a 4^3 grid: 8 hexes, 24 boundary quads, one new sheet.
TEST(Pillow, BoxRegionAddsOneSheetAndOneHexPerQuad) {
  const HexMesh g = make_grid(4, 4, 4);
  const auto shrink = hexes_in_box(g, {0.9, 0.9, 0.9, 3.1, 3.1, 3.1});
  EXPECT_EQ(std::count(shrink.begin(), shrink.end(), 1), 8);
  EXPECT_EQ(shrink_boundary_quads(g, shrink), 24u);
  EXPECT_EQ(pillowed_quad_count(g, shrink, true), 24u);
  expect_one_new_sheet(g, shrink, pillow(g, shrink));
}

// A ball of radius 1.2 around a cell centre holds that cell and its 6 face neighbours (a 3D
// cross, with concave edges): 30 boundary quads. A box reaching the mesh boundary pillows its
// boundary quads as well.
TEST(Pillow, SphereAndBoundaryRegions) {
  const HexMesh g = make_grid(5, 5, 5);
  const auto ball = hexes_in_sphere(g, {2.5, 2.5, 2.5}, 1.2);
  EXPECT_EQ(std::count(ball.begin(), ball.end(), 1), 7);
  EXPECT_EQ(shrink_boundary_quads(g, ball), 30u);
  expect_one_new_sheet(g, ball, pillow(g, ball));
  const auto corner = hexes_in_box(g, {0, 0, 0, 2, 2, 5});
  EXPECT_EQ(std::count(corner.begin(), corner.end(), 1), 20);
  expect_one_new_sheet(g, corner, pillow(g, corner));
  EXPECT_THROW(hexes_in_box(g, {1, 0, 0, 0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(hexes_in_sphere(g, {0, 0, 0}, -1), std::invalid_argument);
}

// Smoothing moves the inner copies (the result differs) and keeps every hex positive; the
// structure is the same.
TEST(Pillow, SmoothingMovesInnerVerticesAndKeepsValidity) {
  const HexMesh g = warp_grid(make_grid(4, 4, 3), GridWarp::kSmooth);
  const auto shrink = hexes_in_sphere(g, {2, 2, 1.5}, 1.0);  // the 2 x 2 x 1 block in the middle
  EXPECT_EQ(std::count(shrink.begin(), shrink.end(), 1), 4);
  PillowOptions o;
  const HexMesh plain = pillow(g, shrink, o);
  o.smooth_passes = 3;
  const HexMesh smooth = pillow(g, shrink, o);
  EXPECT_EQ(smooth.hex_vertices, plain.hex_vertices);
  EXPECT_NE(smooth.coords, plain.coords);
  // Old vertices do not move.
  EXPECT_TRUE(std::equal(g.coords.begin(), g.coords.end(), smooth.coords.begin()));
  expect_one_new_sheet(g, shrink, smooth);
}

// A displaced interior vertex goes back to the average of its neighbours; a move that would
// flatten a hex (the corner of a lone cube onto the plane of its three neighbours: exactly flat
// for a cube of side 3, whose neighbours average to (1, 1, 1)) is refused.
TEST(Pillow, SmoothingRefusesMovesThatFlattenAHex) {
  HexMesh g = make_grid(2, 2, 2);
  const std::uint32_t centre = 1 + 3 * (1 + 3 * 1);
  g.coords[3 * centre] = 1.3;
  const Topology t = Topology::build(g);
  const std::uint32_t movers[] = {centre};
  EXPECT_EQ(smooth_vertices(g, t, movers, 1), 1u);
  EXPECT_NEAR(g.coords[3 * centre], 1.0, 1e-12);
  HexMesh cube = testing::single_hex();
  for (double& x : cube.coords) x *= 3;
  const HexMesh before = cube;
  const Topology tc = Topology::build(cube);
  const std::uint32_t corner[] = {0};
  EXPECT_EQ(smooth_vertices(cube, tc, corner, 2), 0u);
  EXPECT_EQ(cube, before);
}

// On a graded grid (layers growing along z, a sine shift along x) the plain average moves
// interior vertices off their good places and lowers the worst scaled Jacobian; the "no worse"
// rule keeps only moves that do not lower it at the vertex, so the mesh's worst hex never gets
// worse.
TEST(Pillow, NoWorseSmoothingNeverLowersTheWorstHex) {
  HexMesh g = warp_grid(make_grid(4, 4, 4), GridWarp::kSmooth);
  for (std::size_t v = 0; v < g.vertex_count(); ++v) {
    double& x = g.coords[3 * v];
    double& z = g.coords[3 * v + 2];
    z = 0.5 * z * z;
    x += 0.3 * std::sin(x);
  }
  const Topology t = Topology::build(g);
  std::vector<std::uint32_t> inner;
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    if (!t.vertex_on_boundary(VertexId(v))) inner.push_back(v);
  }
  auto worst = [&](const HexMesh& m) { return validate(m, t).quality.min_scaled_jacobian; };
  HexMesh plain = g, careful = g;
  smooth_vertices(plain, t, inner, 3);
  smooth_vertices(careful, t, inner, 3, SmoothRule::kNoWorse);
  EXPECT_LT(worst(plain), worst(g) - 0.05);
  EXPECT_GE(worst(careful), worst(g));
}

}  // namespace
}  // namespace hexproof
