// Random hex meshes as shrinkable recipes: a base mesh from one of the generators (grid,
// polycube, tet-split, revolved square, extruded fan, octree) followed by a short list of operations
// (pillow, dice, relabel, perturb, mirror). A recipe is small, printable and rebuilt exactly, so
// the property suite (through RapidCheck, properties/mesh_gen.h), `hexproof crosscheck` and
// `hexproof fuzz` all draw, print and shrink meshes the same way.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "generators/polycube.h"
#include "generators/random.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// Flags of the hexes within `radius` face steps of hex `start` (the pillowed balls of recipes
// and of the operation laws).
std::vector<std::uint8_t> hex_ball(const Topology& topo, std::uint32_t start, std::uint32_t radius);

enum class BaseKind { kGrid, kPolycube, kTetsplit, kRevolve, kFan, kOctree };

// Built-in closed surfaces for tet-splits, in increasing size at level 0.
enum class TetShape { kSphere, kEllipsoid, kTorus, kBoxHole };

enum class OpKind {
  kPillowAll,     // padding layer under the whole boundary
  kPillowSubset,  // pillow of the hexes within face distance `k` of hex `seed % H`
  kDice,          // dice the sheet through hex `seed % H`'s local axis `seed / H % 3`, `k` times
  kRelabel,       // relabel with `seed`
  kPerturb,       // jitter of amplitude 0.2 with `seed`
  kMirror,        // mirror across axis `k % 3`
};

struct MeshOp {
  OpKind kind = OpKind::kRelabel;
  std::uint64_t seed = 0;
  std::uint32_t k = 0;
  bool operator==(const MeshOp&) const = default;
};

struct MeshRecipe {
  BaseKind base = BaseKind::kGrid;
  // kGrid: nx, ny, nz; kRevolve: cross-section m, steps, quarter turns; kFan: k, layers, unused.
  std::uint32_t size[3] = {1, 1, 1};
  // kPolycube: the voxels (the first at the origin, each later one a face neighbour of an
  // earlier one) and the subdivision. kOctree: a grid of size[0] x size[1] x size[2] cells, the
  // cells listed in `voxels` refined once, the others given transition templates.
  std::vector<generators::Voxel> voxels;
  std::uint32_t subdivisions = 1;
  // kTetsplit: the shape, its refinement level (0 or 1) and whether TetGen refines for quality.
  TetShape shape = TetShape::kSphere;
  std::uint32_t level = 0;
  bool quality = false;
  std::vector<MeshOp> ops;

  bool operator==(const MeshRecipe& o) const;
};

// One line naming the base and the operations, e.g. "grid 2x1x3 | dice sheet(h4,a1) x2 | relabel 17".
std::string describe(const MeshRecipe& r);

// Builds the mesh. Throws std::invalid_argument (or the generators' exceptions) only for
// recipes that no generator function draws (e.g. a hand-written polycube with touching
// voxels); an operation that would not apply (a pillow of an empty set) is skipped.
HexMesh build_mesh(const MeshRecipe& r);

// Bounds for random recipes. `scale` in [0, 1] grows sizes and op counts from their minimum.
struct RecipeLimits {
  double scale = 1.0;
  bool allow_tetsplit = true;
  std::uint32_t max_ops = 3;
  std::optional<BaseKind> only;  // draw this base kind only
};

// A random recipe whose mesh is valid (positively oriented, manifold): polycubes are grown
// face to face and rejected when two voxels meet along an edge or corner only.
MeshRecipe random_recipe(generators::SplitMix64& rng, const RecipeLimits& limits = {});

// Strictly simpler recipes (fewer ops, smaller sizes, fewer voxels, simpler shapes), most
// reducing first. Repeated application terminates: each candidate has a smaller weight().
std::vector<MeshRecipe> simpler_recipes(const MeshRecipe& r);
// A measure that every candidate of simpler_recipes decreases.
std::uint64_t weight(const MeshRecipe& r);

// True when the polycube's voxels meet only across whole faces or not at all (no two voxels
// share just an edge or a corner without a face path around it): its mesh is manifold.
bool polycube_is_manifold(const std::vector<generators::Voxel>& voxels);

}  // namespace hexproof::properties
