// Octree meshes: a box of cubes refined by thirds (every refined cell becomes 3 x 3 x 3 cells)
// where a criterion asks for it, balanced, and made conformal with the transition templates of
// octree_templates.h. This is the kind of mesh the octree methods of the corpus and [Xu18]
// produce before they cut the shape out and pad it.
//
// Rules the tree is brought to before meshing (each only ever refines more):
//  - balance: leaves that touch, even at a corner, differ by at most one level;
//  - templates: a leaf's marked corners (those touching a finer leaf) are none, one corner, one
//    edge or one face; a leaf with any other set of marked corners is refined.
// Then every leaf is replaced by its template; points on a common lattice are merged, so the
// templates of neighbouring leaves share their points and the mesh conforms.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "generators/surfaces.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

struct OctreeBox {
  std::array<double, 3> origin{0, 0, 0};
  double cell = 1.0;                            // edge of a level-0 cell
  std::array<std::uint32_t, 3> cells{1, 1, 1};  // level-0 cells along x, y, z
};

// Whether the cell [lo, hi] at `level` (0 = the box's cells) should be refined. Asked only for
// cells above the finest level.
using RefineCriterion =
    std::function<bool(const std::array<double, 3>& lo, const std::array<double, 3>& hi, std::uint32_t level)>;

struct OctreeStats {
  std::array<std::size_t, 8> leaves_per_level{};          // up to kMaxOctreeLevels + 1 levels
  std::size_t whole = 0, corner = 0, edge = 0, face = 0;  // leaves meshed by each template
  std::size_t refined_by_criterion = 0;                   // cells the criterion asked to refine
  std::size_t refined_for_balance = 0;                    // more cells refined to balance the tree
  std::size_t refined_for_templates = 0;                  // more cells refined because no template fits them
};

struct OctreeMesh {
  HexMesh mesh;
  OctreeStats stats;
};

inline constexpr std::uint32_t kMaxOctreeLevels = 7;
// Cells an octree may have (all levels): 8M cells make a few times 8M hexes at most, within
// the mesh's id limits and a few GB of memory, and the criterion is asked at most 8M times.
inline constexpr std::size_t kMaxOctreeLeaves = std::size_t{1} << 23;

// Refines the box's cells `levels` times at most. Hexes come level by level, leaf by leaf in
// (z, y, x) order, template by template; vertices by lattice position (z, then y, then x).
// Throws UsageError when levels > kMaxOctreeLevels, the box is empty or its lattice
// would not fit in 21 bits per axis, and std::length_error when the tree would have more than
// kMaxOctreeLeaves cells or the mesh would exceed the id limits.
OctreeMesh octree_mesh(const OctreeBox& box, std::uint32_t levels, const RefineCriterion& refine);

struct OctreeOptions {
  std::uint32_t levels = 2;      // refinement levels near the surface
  std::uint32_t resolution = 4;  // level-0 cells along the box's longest side
  double margin = 0.1;           // the box is the surface's bounding box grown by this fraction of its longest side
};

// The box around the surface, refined where a cell meets a triangle of the surface (CGAL AABB
// tree, closed cells). Throws InputError when the surface is empty, flat or names a missing
// point, UsageError when a size is 0.
OctreeMesh octree_around_surface(const TriangleSurface& surface, const OctreeOptions& options = {});

}  // namespace hexproof::generators
