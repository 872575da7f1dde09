#include "generators/relabel.h"

#include <gtest/gtest.h>

#include <set>

#include "generators/grid.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

double signed_volume_corner0(const HexMesh& m, std::uint32_t h) {
  const auto hex = m.hex(HexId(h));
  const Point3 o = m.point(VertexId(hex[0])), a = m.point(VertexId(hex[1])), b = m.point(VertexId(hex[3])),
               c = m.point(VertexId(hex[4]));
  const double ax = a.x - o.x, ay = a.y - o.y, az = a.z - o.z;
  const double bx = b.x - o.x, by = b.y - o.y, bz = b.z - o.z;
  const double cx = c.x - o.x, cy = c.y - o.y, cz = c.z - o.z;
  return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
}

TEST(Relabel, TwentyFourDistinctRotationsEachPositive) {
  const auto& rotations = cube_rotations();
  std::set<std::array<std::uint8_t, 8>> distinct(rotations.begin(), rotations.end());
  EXPECT_EQ(distinct.size(), 24u);
  const HexMesh cube = make_grid(1, 1, 1);
  for (const auto& p : rotations) {
    HexMesh m = cube;
    for (int i = 0; i < 8; ++i) m.hex_vertices[i] = cube.hex_vertices[p[i]];
    EXPECT_GT(signed_volume_corner0(m, 0), 0.0);
  }
}

TEST(Relabel, SameSeedSameMeshDifferentSeedDifferentMesh) {
  const HexMesh grid = make_grid(3, 2, 2);
  EXPECT_EQ(relabel(grid, 7), relabel(grid, 7));
  EXPECT_NE(relabel(grid, 7), relabel(grid, 8));
}

TEST(Relabel, KeepsPointsAndHexesUpToIds) {
  const HexMesh grid = make_grid(2, 2, 2);
  Relabelling r;
  const HexMesh m = relabel(grid, 42, &r);
  ASSERT_EQ(m.vertex_count(), grid.vertex_count());
  for (std::uint32_t v = 0; v < grid.vertex_count(); ++v) {
    EXPECT_EQ(m.point(VertexId(r.new_vertex_of[v])).x, grid.point(VertexId(v)).x);
  }
  for (std::uint32_t h = 0; h < grid.hex_count(); ++h) {
    std::set<std::uint32_t> before, after;
    for (auto v : grid.hex(HexId(h))) before.insert(r.new_vertex_of[v]);
    for (auto v : m.hex(HexId(r.new_hex_of[h]))) after.insert(v);
    EXPECT_EQ(before, after);
    EXPECT_GT(signed_volume_corner0(m, r.new_hex_of[h]), 0.0);
  }
}

}  // namespace
}  // namespace hexproof
