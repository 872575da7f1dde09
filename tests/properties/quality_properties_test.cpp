// The scaled Jacobian recomputed corner by corner (properties/quality_properties.h): hand-worked
// values, a RapidCheck comparison with the validators on jittered hexes, and the crosscheck's
// featured perturbed fan, whose worst term is one corner alone (so a corner left out of the
// minimum changes the min_scaled_jacobian crosscheck compares).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "properties/crosscheck.h"
#include "properties/mesh_recipe.h"
#include "properties/quality_properties.h"
#include "reference/analysis/analysis.h"
#include "validators/geometric_checks.h"

using namespace hexproof::validators;

namespace hexproof {
namespace {

std::array<Point3, 8> unit_cube() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}

// Corner c moved one unit along z, away from the hex (up on the top face, down on the bottom).
// Worked by hand for c = 7, moved to (0, 1, 2): at corner 7 the x column is (1, 0, -1) / sqrt 2,
// the y column (0, 1, 1) / sqrt 2 and the z column (0, 0, 1), determinant 1/2; at its
// neighbours 6 and 4 one column tilts by 45 degrees, 1 / sqrt 2; at 3 the z column only
// lengthens, 1; the centre's axes are (4, 0, -1), (0, 4, 1), (0, 0, 5), 80 / (17 * 5) = 16/17.
// The other corners follow by the cube's symmetry: each pulled corner is the worst, at 1/2.
TEST(ScaledJacobianRecomputed, EachCornerPulledAlongZ) {
  for (std::size_t c = 0; c < 8; ++c) {
    SCOPED_TRACE(c);
    std::array<Point3, 8> p = unit_cube();
    p[c].z += c >= 4 ? 1.0 : -1.0;
    const std::array<double, 9> t = properties::scaled_jacobian_terms(p);
    EXPECT_NEAR(t[c], 0.5, 1e-12);
    EXPECT_NEAR(t[8], 16.0 / 17.0, 1e-12);
    EXPECT_NEAR(properties::scaled_jacobian_recomputed_for(p), 0.5, 1e-12);
    EXPECT_NEAR(hex_geometry(p).scaled_jacobian, 0.5, 1e-12);
  }
  std::array<Point3, 8> p = unit_cube();
  p[7].z = 2;
  const std::array<double, 9> t = properties::scaled_jacobian_terms(p);
  EXPECT_NEAR(t[6], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(t[4], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(t[3], 1.0, 1e-12);
  EXPECT_NEAR(t[0], 1.0, 1e-12);
}

// A unit cube whose corners are jittered by up to `amplitude` (hundredths) in each coordinate;
// RapidCheck shrinks the jitter towards zero.
rc::Gen<std::array<Point3, 8>> jittered_cubes(int amplitude) {
  return rc::gen::map(rc::gen::container<std::vector<int>>(24, rc::gen::inRange(-amplitude, amplitude + 1)),
                      [](const std::vector<int>& d) {
                        std::array<Point3, 8> p = unit_cube();
                        for (std::size_t c = 0; c < 8; ++c) {
                          p[c].x += d[3 * c] / 100.0;
                          p[c].y += d[3 * c + 1] / 100.0;
                          p[c].z += d[3 * c + 2] / 100.0;
                        }
                        return p;
                      });
}

// Up to 0.45 per coordinate: some corners tangle, and the signed terms must still agree.
RC_GTEST_PROP(ScaledJacobianRecomputed, MatchesTheValidatorsOnJitteredHexes, ()) {
  const std::array<Point3, 8> p = *jittered_cubes(45);
  const HexGeometry g = hex_geometry(p);
  bool near_flat = false;
  for (double j : g.corner_jacobian) near_flat |= std::abs(j) < 1e-9;
  RC_PRE(!near_flat);
  RC_ASSERT(std::abs(properties::scaled_jacobian_recomputed_for(p) - g.scaled_jacobian) <= 1e-9);
}

// The fifth featured crosscheck case: a perturbed and relabelled 3-fan of one layer, whose
// worst term over the mesh is corner 7 of one hex, clearly below every other term (the seeds
// were picked for that), so dropping any single corner's term from the minimum is seen in
// quality.min_scaled_jacobian at least for corner 7, and later rounds' relabelling moves it to
// other corners. Its central edge (valence 3) has both ends on the boundary with no other
// irregular edge there: each end is singular only by the rule for a vertex with one irregular
// edge.
TEST(CrosscheckFeatured, PerturbedFanHasOneWorstCornerAndSingularEnds) {
  const std::vector<properties::MeshRecipe> featured = properties::crosscheck_featured_cases();
  ASSERT_EQ(featured.size(), 5u);
  const properties::MeshRecipe& r = featured[4];
  EXPECT_EQ(properties::describe(r), "fan k 3 layers 1 | perturb 0.2 seed 38 | relabel 2");
  const HexMesh m = properties::build_mesh(r);
  ASSERT_EQ(m.hex_count(), 3u);
  double worst = 2, runner_up = 2;
  int worst_corner = -1;
  for (std::size_t h = 0; h < m.hex_count(); ++h) {
    const auto t = properties::scaled_jacobian_terms(hex_points(m, HexId(static_cast<std::uint32_t>(h))));
    for (std::size_t c = 0; c < t.size(); ++c) {
      if (t[c] < worst) {
        runner_up = worst;
        worst = t[c];
        worst_corner = static_cast<int>(c);
      } else {
        runner_up = std::min(runner_up, t[c]);
      }
    }
  }
  EXPECT_EQ(worst_corner, 7);
  EXPECT_GT(runner_up - worst, 0.1);
  EXPECT_GT(worst, 0.0);
  // Two singular vertices (the ends of the valence-3 edge) besides the rim's, where the rim's
  // valence-1 edges meet their boundary neighbours.
  const Analysis a = analyze(m, AnalysisOptions{});
  const SingularityGraph& sing = a.singularities();
  std::size_t ends_with_one_irregular_edge = 0;
  for (VertexId v : sing.singular_vertices()) {
    std::size_t irregular = 0;
    for (EdgeId e : sing.irregular_edges()) {
      const auto ends = a.topology().edge_vertices(e);
      irregular += ends[0] == v || ends[1] == v;
    }
    ends_with_one_irregular_edge += irregular == 1;
  }
  EXPECT_EQ(ends_with_one_irregular_edge, 2u);
}

}  // namespace
}  // namespace hexproof
