#include "generators/octree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "generators/octree_templates.h"
#include "generators/random.h"
#include "generators/surfaces.h"
#include "reference/io/mesh_io.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

double triangle_area(const Point3& a, const Point3& b, const Point3& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  return 0.5 * std::hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
}

// A conforming mesh of the box has all its boundary quads on the box's six faces, covering
// their area exactly: a crack (two templates that do not match) would leave boundary quads
// inside. Also checks validity and positive scaled Jacobians.
void expect_conforming_box(const HexMesh& m, const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  const Topology topo = Topology::build(m);
  const ValidationReport r = validate(m, topo);
  EXPECT_TRUE(r.valid()) << format_summary(r);
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
  EXPECT_EQ(r.euler_volume, 1);
  double area = 0;
  std::size_t off_box = 0;
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    if (!topo.face_on_boundary(FaceId(f))) continue;
    const auto v = topo.face_vertices(FaceId(f));
    std::array<Point3, 4> p{};
    for (int k = 0; k < 4; ++k) p[k] = m.point(v[k]);
    bool on_a_side = false;
    for (int a = 0; a < 3; ++a) {
      for (double plane : {lo[a], hi[a]}) {
        bool all = true;
        for (const Point3& q : p) all = all && std::abs((a == 0 ? q.x : a == 1 ? q.y : q.z) - plane) < 1e-9;
        on_a_side = on_a_side || all;
      }
    }
    off_box += !on_a_side;
    area += triangle_area(p[0], p[1], p[2]) + triangle_area(p[0], p[2], p[3]);
  }
  EXPECT_EQ(off_box, 0u) << "boundary quads inside the box: the templates do not conform";
  const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  EXPECT_NEAR(area, 2 * (dx * dy + dy * dz + dz * dx), 1e-6);
}

// Builds a block of nx x ny x nz unit cells, each filled by the template of the marks it sees
// at its corners (marks on the lattice points of the block), merging equal points.
HexMesh block_of_templates(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz, const std::vector<std::uint8_t>& mark,
                           bool* all_have_templates) {
  std::map<std::array<int, 3>, std::uint32_t> ids;
  HexMesh m;
  *all_have_templates = true;
  static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                        {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (std::uint32_t k = 0; k < nz; ++k)
    for (std::uint32_t j = 0; j < ny; ++j)
      for (std::uint32_t i = 0; i < nx; ++i) {
        std::uint8_t mask = 0;
        for (int c = 0; c < 8; ++c) {
          const std::uint32_t x = i + kCorner[c][0], y = j + kCorner[c][1], z = k + kCorner[c][2];
          if (mark[x + (nx + 1) * (y + (ny + 1) * z)]) mask |= static_cast<std::uint8_t>(1u << c);
        }
        const CellTemplate t = cell_template(mask);
        if (t.kind == TemplateKind::kRefine) {
          *all_have_templates = false;
          return m;
        }
        for (const TemplateHex& h : t.hexes) {
          std::array<std::uint32_t, 8> hex{};
          for (int c = 0; c < 8; ++c) {
            const std::array<int, 3> p{static_cast<int>(6 * i) + h[c][0], static_cast<int>(6 * j) + h[c][1],
                                       static_cast<int>(6 * k) + h[c][2]};
            auto [it, fresh] = ids.emplace(p, static_cast<std::uint32_t>(m.vertex_count()));
            if (fresh) m.add_vertex(p[0] / 6.0, p[1] / 6.0, p[2] / 6.0);
            hex[c] = it->second;
          }
          m.add_hex(hex);
        }
      }
  return m;
}

TEST(OctreeTemplates, KindsAndCounts) {
  std::map<TemplateKind, int> masks;
  for (int mask = 0; mask < 256; ++mask) {
    const CellTemplate t = cell_template(static_cast<std::uint8_t>(mask));
    ++masks[t.kind];
    EXPECT_EQ(t.hexes.size(), template_hex_count(t.kind)) << "mask " << mask;
  }
  // 1 empty mask, 8 corners, 12 edges, 6 faces; every other mask must be refined.
  EXPECT_EQ(masks[TemplateKind::kWhole], 1);
  EXPECT_EQ(masks[TemplateKind::kCorner], 8);
  EXPECT_EQ(masks[TemplateKind::kEdge], 12);
  EXPECT_EQ(masks[TemplateKind::kFace], 6);
  EXPECT_EQ(masks[TemplateKind::kRefine], 256 - 27);
  EXPECT_EQ(cell_template(0b0000'0101).kind, TemplateKind::kRefine);  // two opposite corners of a face
  EXPECT_EQ(cell_template(0b0100'0001).kind, TemplateKind::kRefine);  // opposite corners of the cell
  EXPECT_EQ(cell_template(0b1111'1111).kind, TemplateKind::kRefine);
  EXPECT_EQ(cell_template(0b1001'1001).kind, TemplateKind::kFace);  // x- face: corners 0, 3, 4, 7
}

// Each template alone fills its cell: valid, positive, boundary exactly the cell's faces.
TEST(OctreeTemplates, EachTemplateFillsItsCell) {
  for (int mask = 0; mask < 256; ++mask) {
    if (cell_template(static_cast<std::uint8_t>(mask)).kind == TemplateKind::kRefine) continue;
    SCOPED_TRACE("mask " + std::to_string(mask));
    std::vector<std::uint8_t> marks(8, 0);
    static constexpr int kLattice[8] = {0, 1, 3, 2, 4, 5, 7, 6};  // corner c -> lattice point of a 1x1x1 block
    for (int c = 0; c < 8; ++c) marks[kLattice[c]] = mask >> c & 1;
    bool ok = false;
    const HexMesh m = block_of_templates(1, 1, 1, marks, &ok);
    ASSERT_TRUE(ok);
    expect_conforming_box(m, {0, 0, 0}, {1, 1, 1});
  }
}

// Neighbouring templates conform whatever the marks, as long as every cell has a template:
// random marks on the 27 lattice points of a 2 x 2 x 2 block (and a 3 x 1 x 1 row).
TEST(OctreeTemplates, NeighboursConformForAnyMarks) {
  SplitMix64 rng(20261213);
  int blocks = 0;
  for (int trial = 0; trial < 20000 && blocks < 300; ++trial) {
    std::vector<std::uint8_t> marks(27);
    const std::uint64_t density = 1 + rng.below(4);  // sparse marks have templates more often
    for (auto& x : marks) x = rng.below(8) < density;
    bool ok = false;
    const HexMesh m = block_of_templates(2, 2, 2, marks, &ok);
    if (!ok) continue;
    ++blocks;
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_conforming_box(m, {0, 0, 0}, {2, 2, 2});
  }
  EXPECT_GE(blocks, 100);
  // Every mark pattern of a row of three cells (16 lattice points).
  int rows = 0;
  for (std::uint32_t bits = 0; bits < (1u << 16); ++bits) {
    std::vector<std::uint8_t> marks(16);
    for (int p = 0; p < 16; ++p) marks[p] = bits >> p & 1;
    bool ok = false;
    const HexMesh m = block_of_templates(3, 1, 1, marks, &ok);
    if (!ok) continue;
    ++rows;
    if (rows % 7 != 0) continue;  // a sample keeps the test fast under the sanitizers
    SCOPED_TRACE("row marks " + std::to_string(bits));
    expect_conforming_box(m, {0, 0, 0}, {3, 1, 1});
  }
  EXPECT_GT(rows, 100);
}

// Every mark pattern of two face-adjacent cells, along each axis: wherever both cells have a
// template, the two conform.
TEST(OctreeTemplates, EveryAdjacentPairConforms) {
  int pairs = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const std::uint32_t nx = axis == 0 ? 2 : 1, ny = axis == 1 ? 2 : 1, nz = axis == 2 ? 2 : 1;
    for (std::uint32_t bits = 0; bits < (1u << 12); ++bits) {
      std::vector<std::uint8_t> marks(12);
      for (int p = 0; p < 12; ++p) marks[p] = bits >> p & 1;
      bool ok = false;
      const HexMesh m = block_of_templates(nx, ny, nz, marks, &ok);
      if (!ok) continue;
      ++pairs;
      SCOPED_TRACE("axis " + std::to_string(axis) + " marks " + std::to_string(bits));
      expect_conforming_box(m, {0, 0, 0}, {double(nx), double(ny), double(nz)});
    }
  }
  EXPECT_GT(pairs, 3 * 100);
}

RefineCriterion refine_cells(std::vector<std::array<double, 3>> centres) {
  return [centres](const std::array<double, 3>& lo, const std::array<double, 3>& hi, std::uint32_t) {
    for (const auto& c : centres) {
      if (lo[0] < c[0] && c[0] < hi[0] && lo[1] < c[1] && c[1] < hi[1] && lo[2] < c[2] && c[2] < hi[2]) return true;
    }
    return false;
  };
}

OctreeBox unit_cells(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz) {
  OctreeBox b;
  b.cells = {nx, ny, nz};
  return b;
}

// Worked by hand: one refined cell (27 cubes) and its neighbours' templates.
TEST(Octree, OneRefinedCellHandCounts) {
  struct Case {
    std::array<std::uint32_t, 3> cells;
    std::size_t hexes, face, edge, corner;
  };
  // 2x1x1: the neighbour shares a face (22). 2x2x1: two face neighbours and one across the
  // vertical edge (11): 27 + 44 + 11 = 82. 2x2x2: three face, three edge, one corner
  // neighbour: 27 + 66 + 33 + 4 = 130.
  for (const Case& c : {Case{{2, 1, 1}, 49, 1, 0, 0}, Case{{2, 2, 1}, 82, 2, 1, 0}, Case{{2, 2, 2}, 130, 3, 3, 1}}) {
    const OctreeMesh o =
        octree_mesh(unit_cells(c.cells[0], c.cells[1], c.cells[2]), 1, refine_cells({{0.5, 0.5, 0.5}}));
    EXPECT_EQ(o.mesh.hex_count(), c.hexes);
    EXPECT_EQ(o.stats.face, c.face);
    EXPECT_EQ(o.stats.edge, c.edge);
    EXPECT_EQ(o.stats.corner, c.corner);
    EXPECT_EQ(o.stats.leaves_per_level[1], 27u);
    EXPECT_EQ(o.stats.refined_by_criterion, 1u);
    EXPECT_EQ(o.stats.refined_for_templates, 0u);
    expect_conforming_box(o.mesh, {0, 0, 0}, {double(c.cells[0]), double(c.cells[1]), double(c.cells[2])});
  }
}

// Two diagonal cells of a 2x2x1 block refined: each other cell sees six marked corners (two
// faces), which no template covers, so both are refined too: 4 x 27 cubes.
TEST(Octree, UncoveredMarksAreRefined) {
  const OctreeMesh o = octree_mesh(unit_cells(2, 2, 1), 1, refine_cells({{0.5, 0.5, 0.5}, {1.5, 1.5, 0.5}}));
  EXPECT_EQ(o.stats.refined_by_criterion, 2u);
  EXPECT_EQ(o.stats.refined_for_templates, 2u);
  EXPECT_EQ(o.mesh.hex_count(), 108u);
  EXPECT_EQ(o.mesh.vertex_count(), 7u * 7u * 4u);
  expect_conforming_box(o.mesh, {0, 0, 0}, {2, 2, 1});
}

// A level-2 cell refined next to an unrefined level-0 cell: balance refines that cell too.
TEST(Octree, BalanceRefinesCoarseNeighbours) {
  // Level 0: cell 0 of a 2x1x1 row; level 1: its child at the face x = 1.
  const OctreeMesh o = octree_mesh(unit_cells(2, 1, 1), 2, refine_cells({{0.5, 0.5, 0.5}, {0.9, 0.1, 0.1}}));
  EXPECT_EQ(o.stats.refined_by_criterion, 3u);  // cell 0; at level 1 its centre child and the one at x = 1
  EXPECT_GE(o.stats.refined_for_balance, 1u);
  EXPECT_GT(o.stats.leaves_per_level[2], 0u);
  EXPECT_EQ(o.stats.leaves_per_level[0], 0u);  // cell 1 had to be refined
  expect_conforming_box(o.mesh, {0, 0, 0}, {2, 1, 1});
}

// Regression: a ring of refined cells in one layer. Refining every leaf without a template at
// once also refined the cells above the ring's notches, and their notches the cells above
// them, until the whole box was refined. Notches are filled first now: the refinement stays
// in the ring's layer and its neighbours (the cells of layer 0..2 and 6..8 keep their size).
TEST(Octree, RingStaysInItsLayer) {
  const OctreeMesh o = octree_mesh(unit_cells(16, 16, 9), 1,
                                   [](const std::array<double, 3>& lo, const std::array<double, 3>& hi, std::uint32_t) {
                                     const double x = (lo[0] + hi[0]) / 2 - 8, y = (lo[1] + hi[1]) / 2 - 8;
                                     const double r = std::hypot(x, y), z = (lo[2] + hi[2]) / 2;
                                     return z > 4 && z < 5 && r > 3 && r < 5;
                                   });
  EXPECT_GT(o.stats.refined_for_templates, 0u);
  std::size_t off_lattice_far = 0;
  for (std::size_t p = 0; p < o.mesh.vertex_count(); ++p) {
    const double* q = &o.mesh.coords[3 * p];
    const bool on_lattice = q[0] == std::round(q[0]) && q[1] == std::round(q[1]) && q[2] == std::round(q[2]);
    off_lattice_far += !on_lattice && (q[2] < 3 || q[2] > 6);
  }
  EXPECT_EQ(off_lattice_far, 0u);
  EXPECT_LT(o.mesh.hex_count(), 16u * 16 * 9 * 27 / 4);
  expect_conforming_box(o.mesh, {0, 0, 0}, {16, 16, 9});
}

std::size_t template_total(const OctreeStats& s) { return s.whole * 1 + s.corner * 4 + s.edge * 11 + s.face * 22; }

TEST(Octree, AroundBuiltInSurfaces) {
  for (const char* shape : {"sphere", "torus", "box-hole"}) {
    SCOPED_TRACE(shape);
    OctreeOptions o;
    o.levels = 2;
    o.resolution = 4;
    o.margin = 0.25;
    const OctreeMesh a = octree_around_surface(builtin_surface(shape), o);
    EXPECT_EQ(a.mesh.hex_count(), template_total(a.stats));
    EXPECT_GT(a.stats.leaves_per_level[o.levels], 0u);
    EXPECT_GT(a.stats.face + a.stats.edge + a.stats.corner, 0u);
    std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::size_t p = 0; p < a.mesh.vertex_count(); ++p) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], a.mesh.coords[3 * p + k]);
        hi[k] = std::max(hi[k], a.mesh.coords[3 * p + k]);
      }
    }
    expect_conforming_box(a.mesh, lo, hi);
    const OctreeMesh b = octree_around_surface(builtin_surface(shape), o);
    EXPECT_EQ(write_mesh_bytes(a.mesh, MeshFormat::kMedit, false), write_mesh_bytes(b.mesh, MeshFormat::kMedit, false));
  }
}

// Every finest leaf meets the surface or was refined for balance or templates; a coarse mesh
// far from the surface keeps level-0 cells.
TEST(Octree, RefinesOnlyNearTheSurface) {
  OctreeOptions o;
  o.levels = 1;
  o.resolution = 8;
  o.margin = 0.5;
  const OctreeMesh a = octree_around_surface(sphere_surface(2), o);
  EXPECT_GT(a.stats.leaves_per_level[0], 0u);
  EXPECT_EQ(a.stats.leaves_per_level[1] % 27, 0u);
  EXPECT_GE(a.stats.leaves_per_level[1], 27 * a.stats.refined_by_criterion);
}

TEST(Octree, RefusesBadInput) {
  EXPECT_THROW(octree_mesh(unit_cells(1, 1, 1), kMaxOctreeLevels + 1, refine_cells({})), std::invalid_argument);
  EXPECT_THROW(octree_mesh(unit_cells(0, 1, 1), 1, refine_cells({})), std::invalid_argument);
  EXPECT_THROW(octree_mesh(unit_cells(5000, 1, 1), 6, refine_cells({})), std::invalid_argument);  // lattice
  // Too many cells is refused early, before the memory (and the criterion's time) is spent.
  EXPECT_THROW(octree_mesh(unit_cells(300, 300, 300), 1, refine_cells({})), std::length_error);
  const auto everywhere = [](const std::array<double, 3>&, const std::array<double, 3>&, std::uint32_t) {
    return true;
  };
  EXPECT_THROW(octree_mesh(unit_cells(1, 1, 1), 6, everywhere), std::length_error);
  OctreeOptions o;
  o.resolution = 0;
  EXPECT_THROW(octree_around_surface(sphere_surface(1), o), std::invalid_argument);
  EXPECT_THROW(octree_around_surface(TriangleSurface{}, {}), std::invalid_argument);
  // No refinement at all: the plain grid of level-0 cells.
  const OctreeMesh g = octree_mesh(unit_cells(2, 3, 1), 2, refine_cells({}));
  EXPECT_EQ(g.mesh.hex_count(), 6u);
  EXPECT_EQ(g.mesh.vertex_count(), 24u);
}

}  // namespace
}  // namespace hexproof
