// RapidCheck generators of mesh recipes (properties/mesh_recipe.h). Header-only so that the
// hexproof_properties library does not depend on RapidCheck; include it from tests only.
//
// A recipe is drawn from one 64-bit seed taken from RapidCheck's Random, with sizes growing with
// RapidCheck's size parameter (0..100), and shrinks through simpler_recipes(): fewer
// operations, smaller grids, fewer voxels, smaller n and k, simpler tet-split shapes.
#pragma once

#include <algorithm>
#include <ostream>

#include <rapidcheck.h>

#include "properties/mesh_recipe.h"

namespace hexproof::properties {

// How RapidCheck prints a recipe in a counterexample (found by argument-dependent lookup).
inline void showValue(const MeshRecipe& r, std::ostream& os) { os << describe(r); }

inline rc::Shrinkable<MeshRecipe> shrinkable_recipe(MeshRecipe r) {
  return rc::shrinkable::shrinkRecur(std::move(r),
                                     [](const MeshRecipe& x) { return rc::seq::fromContainer(simpler_recipes(x)); });
}

// Random recipes within `limits`; limits.scale is multiplied by size / 100.
inline rc::Gen<MeshRecipe> mesh_recipes(RecipeLimits limits = {}) {
  return rc::Gen<MeshRecipe>([limits](const rc::Random& random, int size) {
    rc::Random rnd = random;
    generators::SplitMix64 rng(rnd.next());
    RecipeLimits l = limits;
    l.scale = limits.scale * std::clamp(size, 0, 100) / 100.0;
    return shrinkable_recipe(random_recipe(rng, l));
  });
}

// Recipes of one base kind only (the same limits and shrinking).
inline rc::Gen<MeshRecipe> mesh_recipes_of(BaseKind kind, RecipeLimits limits = {}) {
  limits.only = kind;
  return mesh_recipes(limits);
}

}  // namespace hexproof::properties
