// The sheet measures run a block of hexes at a time, with each block's thicknesses measured
// once (a neighbour outside the block is measured from its corners) and one block's sums
// beside the next block's measures. On a mesh of more
// than one block, with hex ids shuffled so that most face neighbours lie in other blocks, the
// density measure is the definition's (recomputed here hex by hex, from the corners), and every
// sheet measure is the same with one and with two threads; the features too. (The doublets
// found per block of hexes: tests/constraints/constraints_test.cpp, DoubletIsFlagged.)
#include "reference/constraints/constraints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <tbb/global_control.h>

#include "constraints/structured_mesh.h"
#include "generators/grid.h"
#include "generators/relabel.h"
#include "reference/mesh/reference_cell.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using Measured = testing::StructuredMesh;

std::unique_ptr<Measured> prepare(HexMesh m) { return testing::structured(std::move(m)); }

ConstraintReport measure_with_threads(const Measured& m, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  return measure_constraints(m.mesh, m.topo, m.dual);
}

// Mean length of the hex's four edges along `axis`, straight from its corners.
double thickness(const HexMesh& mesh, HexId h, int axis) {
  const auto v = mesh.hex(h);
  double t = 0;
  for (int le = 4 * axis; le < 4 * axis + 4; ++le) {
    const Point3 a = mesh.point(VertexId(v[cell::kEdgeVertices[le][0]]));
    const Point3 b = mesh.point(VertexId(v[cell::kEdgeVertices[le][1]]));
    const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
    t += std::sqrt(dx * dx + dy * dy + dz * dz) / 4;
  }
  return t;
}

// 36 x 34 x 34 = 41,616 hexes: two blocks of the measures (2^15 hexes each).
HexMesh shuffled_warped_grid() { return relabel(warp_grid(make_grid(36, 34, 34), GridWarp::kSmooth), 11); }

TEST(SheetQualityBlocks, DensityIsTheDefinitionAcrossBlocks) {
  const auto m = prepare(shuffled_warped_grid());
  ASSERT_GT(m->topo.hex_count(), std::size_t{1} << 15);
  const ConstraintReport r = measure_with_threads(*m, 2);
  const std::size_t ns = m->dual.sheet_count();
  std::vector<double> lo(ns, std::numeric_limits<double>::infinity()), hi(ns, -std::numeric_limits<double>::infinity());
  std::vector<std::uint64_t> n(ns, 0);
  for (HexId h : m->topo.hexes()) {
    for (int a = 0; a < 3; ++a) {
      const double t0 = thickness(m->mesh, h, a);
      double d = std::numeric_limits<double>::infinity();
      for (int lf = 2 * a; lf < 2 * a + 2; ++lf) {
        for (HalfFace other : m->topo.face_halffaces(m->topo.hex_face(h, lf))) {
          if (other.hex() == h) continue;
          const double t1 = thickness(m->mesh, other.hex(), cell::face_axis(other.local()));
          d = std::min(d, std::min(t0, t1) / std::max(t0, t1));
        }
      }
      if (!std::isfinite(d)) continue;
      const std::uint32_t s = m->dual.sheet_of_slot(h, a);
      lo[s] = std::min(lo[s], d);
      hi[s] = std::max(hi[s], d);
      ++n[s];
    }
  }
  ASSERT_EQ(r.sheets.size(), ns);
  for (std::size_t s = 0; s < ns; ++s) {
    EXPECT_EQ(r.sheets[s].density.count, n[s]) << "sheet " << s;
    EXPECT_DOUBLE_EQ(r.sheets[s].density.min, lo[s]) << "sheet " << s;
    EXPECT_DOUBLE_EQ(r.sheets[s].density.max, hi[s]) << "sheet " << s;
  }
  EXPECT_LT(*std::min_element(lo.begin(), lo.end()), 1.0);  // the warp makes layers uneven
  EXPECT_TRUE(r.hex_doublets.empty());
}

bool same(const Stats& a, const Stats& b) {
  return a.count == b.count && a.min == b.min && a.mean == b.mean && a.max == b.max;
}

TEST(SheetQualityBlocks, SameMeasuresWithOneAndTwoThreads) {
  const auto m = prepare(shuffled_warped_grid());
  const ConstraintReport one = measure_with_threads(*m, 1), two = measure_with_threads(*m, 2);
  ASSERT_EQ(one.sheets.size(), two.sheets.size());
  for (std::size_t s = 0; s < one.sheets.size(); ++s) {
    const SheetQuality &a = one.sheets[s], &b = two.sheets[s];
    EXPECT_TRUE(same(a.orthogonality, b.orthogonality) && same(a.curvature, b.curvature) &&
                same(a.keystone, b.keystone) && same(a.density, b.density))
        << "sheet " << s;
    EXPECT_EQ(a.regular_edges, b.regular_edges);
  }
  EXPECT_EQ(one.near_doublets.size(), two.near_doublets.size());
}

// The boundary faces, the sharp edges and the hexes at the feature vertices are found in
// parallel blocks too: on a shuffled box of several blocks of hexes and faces they are the
// sequential definitions' (every boundary face in increasing id, a box's 6 surfaces, 12 curves
// and 8 corners each in one hex), with one and with two threads.
TEST(SheetQualityBlocks, FeaturesOfAShuffledBoxOfManyBlocks) {
  const auto m = prepare(relabel(make_grid(40, 30, 30), 5));
  for (const int threads : {1, 2}) {
    const ConstraintReport r = measure_with_threads(*m, threads);
    std::vector<FaceId> boundary;
    for (FaceId f : m->topo.faces()) {
      if (m->topo.face_on_boundary(f)) boundary.push_back(f);
    }
    EXPECT_EQ(r.features.boundary_faces, boundary);
    EXPECT_EQ(r.features.surface_count, 6u);
    EXPECT_EQ(r.features.feature_edges.size(), 4u * (40 + 30 + 30));
    EXPECT_EQ(r.features.curves.chains.size(), 12u);
    ASSERT_EQ(r.vertices.size(), 8u);
    for (const VertexCapture& v : r.vertices) {
      EXPECT_EQ(v.centroids, 1u);
      EXPECT_TRUE(v.satisfied());
    }
    EXPECT_TRUE(r.boundary_satisfied());
    EXPECT_TRUE(r.hex_doublets.empty());
  }
}

}  // namespace
}  // namespace hexproof
