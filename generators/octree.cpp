#include "generators/octree.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "generators/octree_templates.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

constexpr std::uint64_t kAxisBits = 21;
constexpr std::uint64_t kAxisLimit = std::uint64_t{1} << kAxisBits;
constexpr std::uint64_t kAxisMask = kAxisLimit - 1;

using Cell = std::array<std::uint64_t, 3>;

std::uint64_t pack(std::uint64_t i, std::uint64_t j, std::uint64_t k) {
  return (k << (2 * kAxisBits)) | (j << kAxisBits) | i;
}
Cell unpack(std::uint64_t key) { return {key & kAxisMask, (key >> kAxisBits) & kAxisMask, key >> (2 * kAxisBits)}; }

void sort_unique(std::vector<std::uint64_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Adds `more` (sorted, unique) to `into` (sorted, unique); returns how many were new.
std::size_t merge_into(std::vector<std::uint64_t>& into, const std::vector<std::uint64_t>& more) {
  std::vector<std::uint64_t> out;
  out.reserve(into.size() + more.size());
  std::set_union(into.begin(), into.end(), more.begin(), more.end(), std::back_inserter(out));
  const std::size_t added = out.size() - into.size();
  into.swap(out);
  return added;
}

// The refinement state: for each level below the finest, the sorted keys of its refined cells.
// A cell of level L > 0 exists when its parent (coordinates / 3) is refined.
class Tree {
 public:
  Tree(const std::array<std::uint32_t, 3>& base, std::uint32_t levels) : levels_(levels), refined_(levels) {
    extent_.resize(levels + 1);
    for (std::uint32_t l = 0; l <= levels; ++l) {
      for (int a = 0; a < 3; ++a) extent_[l][a] = l == 0 ? base[a] : extent_[l - 1][a] * 3;
    }
  }
  std::uint32_t levels() const { return levels_; }
  const Cell& extent(std::uint32_t level) const { return extent_[level]; }
  std::vector<std::uint64_t>& refined(std::uint32_t level) { return refined_[level]; }
  const std::vector<std::uint64_t>& refined(std::uint32_t level) const { return refined_[level]; }

  bool inside(std::uint32_t level, std::int64_t i, std::int64_t j, std::int64_t k) const {
    const Cell& e = extent_[level];
    return i >= 0 && j >= 0 && k >= 0 && static_cast<std::uint64_t>(i) < e[0] && static_cast<std::uint64_t>(j) < e[1] &&
           static_cast<std::uint64_t>(k) < e[2];
  }
  bool is_refined(std::uint32_t level, std::uint64_t key) const {
    return level < levels_ && std::binary_search(refined_[level].begin(), refined_[level].end(), key);
  }
  bool exists(std::uint32_t level, const Cell& c) const {
    return level == 0 || is_refined(level - 1, pack(c[0] / 3, c[1] / 3, c[2] / 3));
  }

  // Calls f(key) for each cell of `level` within one step (faces, edges, corners and the cell
  // itself when `self`) of the cell `key`, inside the box.
  template <class F>
  void for_each_neighbour(std::uint32_t level, std::uint64_t key, bool self, F f) const {
    const Cell c = unpack(key);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!self && di == 0 && dj == 0 && dk == 0) continue;
          const std::int64_t i = static_cast<std::int64_t>(c[0]) + di, j = static_cast<std::int64_t>(c[1]) + dj,
                             k = static_cast<std::int64_t>(c[2]) + dk;
          if (inside(level, i, j, k))
            f(pack(static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j), static_cast<std::uint64_t>(k)));
        }
  }

  // The corners of the cell that touch a refined cell of the same level (bit = reference-cell
  // corner), i.e. the corners a finer leaf touches once the tree is balanced.
  std::uint8_t marked_corners(std::uint32_t level, std::uint64_t key) const {
    if (level >= levels_) return 0;
    static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const Cell c = unpack(key);
    std::uint8_t mask = 0;
    for (int corner = 0; corner < 8; ++corner) {
      bool marked = false;
      for (int b = 0; b < 8 && !marked; ++b) {  // the 8 cells around the corner point
        const std::int64_t i = static_cast<std::int64_t>(c[0]) + kCorner[corner][0] - 1 + (b & 1);
        const std::int64_t j = static_cast<std::int64_t>(c[1]) + kCorner[corner][1] - 1 + (b >> 1 & 1);
        const std::int64_t k = static_cast<std::int64_t>(c[2]) + kCorner[corner][2] - 1 + (b >> 2 & 1);
        marked = inside(level, i, j, k) &&
                 is_refined(level, pack(static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j),
                                        static_cast<std::uint64_t>(k)));
      }
      if (marked) mask |= static_cast<std::uint8_t>(1u << corner);
    }
    return mask;
  }

  // The leaves of a level, sorted.
  std::vector<std::uint64_t> leaves(std::uint32_t level) const {
    std::vector<std::uint64_t> out;
    auto keep = [&](std::uint64_t key) {
      if (!is_refined(level, key)) out.push_back(key);
    };
    if (level == 0) {
      const Cell& e = extent_[0];
      for (std::uint64_t k = 0; k < e[2]; ++k)
        for (std::uint64_t j = 0; j < e[1]; ++j)
          for (std::uint64_t i = 0; i < e[0]; ++i) keep(pack(i, j, k));
      return out;
    }
    for (std::uint64_t parent : refined_[level - 1]) {
      const Cell p = unpack(parent);
      for (std::uint64_t k = 0; k < 3; ++k)
        for (std::uint64_t j = 0; j < 3; ++j)
          for (std::uint64_t i = 0; i < 3; ++i) keep(pack(3 * p[0] + i, 3 * p[1] + j, 3 * p[2] + k));
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::uint32_t levels_;
  std::vector<Cell> extent_;
  std::vector<std::vector<std::uint64_t>> refined_;
};

// Refines, finest level first, the parents of every cell next to a refined cell, so that the
// neighbours of a refined cell exist at its level: leaves touching each other then differ by at
// most one level. One pass suffices, since it only adds refined cells to coarser levels.
std::size_t balance(Tree& tree) {
  std::size_t added = 0;
  for (std::uint32_t level = tree.levels(); level > 1;) {
    --level;  // levels - 1 down to 1
    std::vector<std::uint64_t> parents;
    for (std::uint64_t key : tree.refined(level)) {
      tree.for_each_neighbour(level, key, true, [&](std::uint64_t n) {
        const Cell c = unpack(n);
        parents.push_back(pack(c[0] / 3, c[1] / 3, c[2] / 3));
      });
    }
    sort_unique(parents);
    added += merge_into(tree.refined(level - 1), parents);
  }
  return added;
}

// Refines leaves whose marked corners no template covers; returns how many. Only the leaves
// with the most marked corners are refined in one call: they sit in the notches of the refined
// region (two or three marked faces), and filling a notch often turns its neighbours' marks
// into one face. Refining every uncovered leaf at once would also refine the cells above a
// notch, whose own notches spread the refinement across the whole box.
std::size_t refine_for_templates(Tree& tree) {
  std::vector<std::vector<std::uint64_t>> refine(tree.levels());
  int most = 0;
  for (std::uint32_t level = 0; level < tree.levels(); ++level) {
    std::vector<std::uint64_t> candidates;  // leaves next to a refined cell: the only marked ones
    for (std::uint64_t key : tree.refined(level)) {
      tree.for_each_neighbour(level, key, false, [&](std::uint64_t n) {
        if (!tree.is_refined(level, n) && tree.exists(level, unpack(n))) candidates.push_back(n);
      });
    }
    sort_unique(candidates);
    for (std::uint64_t key : candidates) {
      const std::uint8_t marks = tree.marked_corners(level, key);
      if (cell_template(marks).kind != TemplateKind::kRefine) continue;
      const int count = std::popcount(marks);
      if (count < most) continue;
      if (count > most) {
        for (auto& r : refine) r.clear();
        most = count;
      }
      refine[level].push_back(key);
    }
  }
  std::size_t added = 0;
  for (std::uint32_t level = 0; level < tree.levels(); ++level) added += merge_into(tree.refined(level), refine[level]);
  return added;
}

// Refuses trees whose leaves would not fit the mesh's id limits, before the memory for them is
// spent (each refined cell becomes 27 leaves, and a leaf at most 22 hexes).
void check_size(const Tree& tree) {
  const Cell& base = tree.extent(0);
  std::size_t cells = base[0] * base[1] * base[2];
  for (std::uint32_t level = 0; level < tree.levels(); ++level) cells += 27 * tree.refined(level).size();
  if (cells > kMaxOctreeLeaves) {
    throw std::length_error("octree: more than " + std::to_string(kMaxOctreeLeaves) +
                            " cells; use fewer levels or a coarser resolution");
  }
}

}  // namespace

OctreeMesh octree_mesh(const OctreeBox& box, std::uint32_t levels, const RefineCriterion& refine) {
  if (levels > kMaxOctreeLevels) {
    throw UsageError("octree: at most " + std::to_string(kMaxOctreeLevels) + " levels");
  }
  if (!(box.cell > 0) || !std::isfinite(box.cell) || box.cells[0] == 0 || box.cells[1] == 0 || box.cells[2] == 0) {
    throw UsageError("octree: the box needs a positive cell size and at least one cell per axis");
  }
  std::uint64_t base_steps = 6;  // lattice steps per level-0 cell: templates put points at sixths of the finest cells
  for (std::uint32_t l = 0; l < levels; ++l) base_steps *= 3;
  for (std::uint32_t c : box.cells) {
    if (std::uint64_t{c} * base_steps >= kAxisLimit) {
      throw UsageError("octree: " + std::to_string(c) + " cells refined " + std::to_string(levels) +
                                  " times do not fit the 21-bit lattice; use fewer cells or levels");
    }
  }
  const double step = box.cell / static_cast<double>(base_steps);
  auto steps_of = [&](std::uint32_t level) {  // lattice steps along a cell of `level`
    std::uint64_t s = base_steps;
    for (std::uint32_t l = 0; l < level; ++l) s /= 3;
    return s;
  };
  OctreeMesh out;
  OctreeStats& st = out.stats;

  // The criterion, level by level: only cells that exist are asked.
  Tree tree(box.cells, levels);
  check_size(tree);
  for (std::uint32_t level = 0; level < levels; ++level) {
    const std::uint64_t cell_steps = steps_of(level);
    std::vector<std::uint64_t>& refined = tree.refined(level);
    for (std::uint64_t key : tree.leaves(level)) {
      const Cell c = unpack(key);
      std::array<double, 3> lo{}, hi{};
      for (int a = 0; a < 3; ++a) {
        lo[a] = box.origin[a] + static_cast<double>(c[a] * cell_steps) * step;
        hi[a] = box.origin[a] + static_cast<double>((c[a] + 1) * cell_steps) * step;
      }
      if (refine(lo, hi, level)) refined.push_back(key);
    }
    st.refined_by_criterion += refined.size();
    check_size(tree);
  }
  for (;;) {
    st.refined_for_balance += balance(tree);
    check_size(tree);
    const std::size_t more = refine_for_templates(tree);
    if (more == 0) break;
    st.refined_for_templates += more;
  }

  // Leaves and their templates, then the mesh.
  struct Leaf {
    std::uint32_t level;
    std::uint64_t key;
    CellTemplate t;
  };
  std::vector<Leaf> leaves;
  std::size_t hexes = 0;
  for (std::uint32_t level = 0; level <= levels; ++level) {
    for (std::uint64_t key : tree.leaves(level)) {
      const CellTemplate t = cell_template(tree.marked_corners(level, key));
      if (t.kind == TemplateKind::kRefine) throw InternalError("octree: a leaf has no template after refining");
      leaves.push_back({level, key, t});
      hexes += t.hexes.size();
      ++st.leaves_per_level[level];
      switch (t.kind) {
        case TemplateKind::kWhole:
          ++st.whole;
          break;
        case TemplateKind::kCorner:
          ++st.corner;
          break;
        case TemplateKind::kEdge:
          ++st.edge;
          break;
        case TemplateKind::kFace:
          ++st.face;
          break;
        case TemplateKind::kRefine:
          break;
      }
    }
  }
  if (hexes > kMaxHexes) throw std::length_error("octree: " + std::to_string(hexes) + " hexes exceed the id limit");

  std::vector<std::uint64_t> corner_keys;
  corner_keys.reserve(8 * hexes);
  for (const Leaf& leaf : leaves) {
    const std::uint64_t cell_steps = steps_of(leaf.level);
    const std::uint64_t sixth = cell_steps / 6;
    const Cell c = unpack(leaf.key);
    for (const TemplateHex& h : leaf.t.hexes) {
      for (const SixthPoint& p : h) {
        corner_keys.push_back(
            pack(c[0] * cell_steps + p[0] * sixth, c[1] * cell_steps + p[1] * sixth, c[2] * cell_steps + p[2] * sixth));
      }
    }
  }
  std::vector<std::uint64_t> points = corner_keys;
  sort_unique(points);
  if (points.size() > kMaxVertices) throw std::length_error("octree: too many vertices");
  HexMesh& m = out.mesh;
  m.coords.reserve(3 * points.size());
  for (std::uint64_t key : points) {
    const Cell p = unpack(key);
    m.add_vertex(box.origin[0] + static_cast<double>(p[0]) * step, box.origin[1] + static_cast<double>(p[1]) * step,
                 box.origin[2] + static_cast<double>(p[2]) * step);
  }
  m.hex_vertices.reserve(corner_keys.size());
  for (std::uint64_t key : corner_keys) {
    m.hex_vertices.push_back(
        static_cast<std::uint32_t>(std::lower_bound(points.begin(), points.end(), key) - points.begin()));
  }
  return out;
}

OctreeMesh octree_around_surface(const TriangleSurface& surface, const OctreeOptions& options) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangle = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
  using Tree3 = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  if (surface.triangles.empty()) throw InputError("octree: the surface has no triangle");
  if (options.resolution == 0) throw UsageError("octree: the resolution must be at least 1");
  if (!(options.margin >= 0) || !std::isfinite(options.margin)) {
    throw UsageError("octree: the margin must be a non-negative number");
  }
  const std::size_t np = surface.points.size() / 3;
  std::vector<Triangle> triangles;
  triangles.reserve(surface.triangles.size());
  std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& t : surface.triangles) {
    std::array<Kernel::Point_3, 3> p;
    for (int c = 0; c < 3; ++c) {
      if (t[c] >= np) throw InputError("octree: a triangle names a point that does not exist");
      const double* q = &surface.points[3 * std::size_t{t[c]}];
      p[c] = Kernel::Point_3(q[0], q[1], q[2]);
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], q[a]);
        hi[a] = std::max(hi[a], q[a]);
      }
    }
    triangles.emplace_back(p[0], p[1], p[2]);
  }
  const double longest = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(longest > 0) || !std::isfinite(longest))
    throw InputError("octree: the surface is flat or not finite");
  OctreeBox box;
  box.cell = longest * (1 + 2 * options.margin) / options.resolution;
  for (int a = 0; a < 3; ++a) {
    const double extent = hi[a] - lo[a] + 2 * options.margin * longest;
    box.cells[a] = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::ceil(extent / box.cell - 1e-9)));
    box.origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * box.cells[a] * box.cell;
  }
  const Tree3 tree(triangles.begin(), triangles.end());
  return octree_mesh(box, options.levels,
                     [&](const std::array<double, 3>& a, const std::array<double, 3>& b, std::uint32_t) {
                       return tree.do_intersect(CGAL::Bbox_3(a[0], a[1], a[2], b[0], b[1], b[2]));
                     });
}

}  // namespace hexproof::generators
