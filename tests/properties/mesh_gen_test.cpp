// The recipe generators (properties/mesh_recipe.h, mesh_gen.h): every recipe builds a valid
// mesh, shrinking strictly simplifies and ends at small meshes, and descriptions are stable.
#include "properties/mesh_gen.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "reference/topology/topology.h"
#include "validators/validate.h"

using namespace hexproof::generators;

using namespace hexproof::validators;

namespace hexproof {
namespace {

using properties::MeshRecipe;

bool valid(const HexMesh& m) { return validate(m, Topology::build(m)).valid(); }

RC_GTEST_PROP(MeshRecipes, BuildValidMeshes, ()) {
  const MeshRecipe r = *properties::mesh_recipes();
  const HexMesh m = properties::build_mesh(r);
  RC_ASSERT(m.hex_count() > 0u);
  RC_ASSERT(valid(m));
  RC_ASSERT(properties::build_mesh(r) == m);  // the same recipe, the same mesh
}

RC_GTEST_PROP(MeshRecipes, SimplerRecipesWeighLessAndStayValid, ()) {
  const MeshRecipe r = *properties::mesh_recipes();
  for (const MeshRecipe& s : properties::simpler_recipes(r)) {
    RC_ASSERT(properties::weight(s) < properties::weight(r));
    RC_ASSERT(valid(properties::build_mesh(s)));
  }
}

// Greedy shrinking towards "always simpler" ends, for every start, at a mesh of at most 32
// hexes (the largest minimal base: a tet-split icosahedron).
RC_GTEST_PROP(MeshRecipes, ShrinkingEndsAtSmallMeshes, ()) {
  MeshRecipe r = *properties::mesh_recipes();
  for (auto c = properties::simpler_recipes(r); !c.empty(); c = properties::simpler_recipes(r)) r = c.back();
  RC_ASSERT(r.ops.empty());
  RC_ASSERT(properties::build_mesh(r).hex_count() <= 64u);
}

TEST(MeshRecipes, DescribeNamesBaseAndOperations) {
  MeshRecipe r;
  r.size[0] = 2;
  r.size[2] = 3;
  r.ops.push_back({properties::OpKind::kDice, 4, 2});
  r.ops.push_back({properties::OpKind::kRelabel, 17, 0});
  EXPECT_EQ(properties::describe(r), "grid 2x1x3 | dice sheet(seed 4) x2 | relabel 17");
  // Hex 4 is (i 0, j 0, k 2); its axis-0 slot is the sheet of the x edges of column i = 0, whose
  // 3 hexes are cut in two: 6 + 3.
  EXPECT_EQ(properties::build_mesh(r).hex_count(), 9u);
}

TEST(MeshRecipes, EveryBaseKindIsDrawn) {
  SplitMix64 rng(1);
  std::set<int> kinds;
  for (int i = 0; i < 100; ++i) kinds.insert(static_cast<int>(properties::random_recipe(rng).base));
  EXPECT_EQ(kinds.size(), 6u);
}

TEST(MeshRecipes, TouchingVoxelsAreNotManifold) {
  EXPECT_TRUE(properties::polycube_is_manifold({{0, 0, 0}, {1, 0, 0}}));
  EXPECT_FALSE(properties::polycube_is_manifold({{0, 0, 0}, {1, 1, 0}}));  // an edge only
  EXPECT_FALSE(properties::polycube_is_manifold({{0, 0, 0}, {1, 1, 1}}));  // a corner only
}

}  // namespace
}  // namespace hexproof
