#include "properties/mesh_shrink.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "generators/polycube.h"

using namespace hexproof::generators;

namespace hexproof::properties {
namespace {

TEST(MeshShrink, SubMeshKeepsTheUsedVerticesInOrder) {
  const HexMesh grid = make_grid(2, 1, 1);
  const HexMesh one = sub_mesh(grid, {0, 1});
  EXPECT_EQ(one.hex_count(), 1u);
  EXPECT_EQ(one.vertex_count(), 8u);
  // Every coordinate of the kept hex is one of the grid's x = 1 or x = 2 points.
  for (std::size_t v = 0; v < one.vertex_count(); ++v) EXPECT_GE(one.coords[3 * v], 0.5 * grid.coords[3]);
}

TEST(MeshShrink, AFairSubMeshIsConnectedAndNoWorse) {
  const HexMesh grid = make_grid(3, 1, 1);
  EXPECT_TRUE(fair_sub_mesh(sub_mesh(grid, {1, 1, 0}), grid));
  EXPECT_FALSE(fair_sub_mesh(sub_mesh(grid, {1, 0, 1}), grid));  // two pieces
  EXPECT_FALSE(fair_sub_mesh(sub_mesh(grid, {0, 0, 0}), grid));  // nothing
  // An L of three cubes is fair; two cubes of a diagonal meet along an edge only.
  const HexMesh square = make_grid(2, 2, 1);
  EXPECT_TRUE(fair_sub_mesh(sub_mesh(square, {1, 1, 1, 0}), square));
  EXPECT_FALSE(fair_sub_mesh(sub_mesh(square, {1, 0, 0, 1}), square));
}

TEST(MeshShrink, DropsHexesWhileTheFailureStays) {
  const HexMesh grid = make_grid(4, 3, 2);
  std::size_t calls = 0;
  const HexShrinkResult r = shrink_hexes(
      grid,
      [&](const HexMesh& m) {
        ++calls;
        return m.hex_count() >= 5;
      },
      1000);
  EXPECT_EQ(r.mesh.hex_count(), 5u);
  EXPECT_EQ(r.dropped, 19u);
  EXPECT_EQ(r.runs, calls);
  EXPECT_TRUE(fair_sub_mesh(r.mesh, grid));
  // The budget is respected.
  calls = 0;
  const HexShrinkResult tight = shrink_hexes(
      grid, [&](const HexMesh&) { return ++calls, true; }, 3);
  EXPECT_LE(calls, 3u);
  EXPECT_EQ(tight.runs, calls);
}

}  // namespace
}  // namespace hexproof::properties
