#include "generators/graft.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "generators/grid.h"
#include "reference/dual/fine_dual.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// A 2 x 2 patch of the top of a 4 x 4 x 2 grid: its 4 hexes are pillowed without their top
// quads: 8 side + 4 bottom interface quads, so 12 new hexes; one new sheet, not closed, meeting
// the boundary in one loop; 8 new boundary quads ring the patch; the top stays flat.
TEST(Graft, CapturesALoopAroundABoundaryPatch) {
  const HexMesh g = make_grid(4, 4, 2);
  const auto shrink = hexes_under_boundary_box(g, {1, 1, 1.9, 3, 3, 2.1});
  EXPECT_EQ(std::count(shrink.begin(), shrink.end(), 1), 4);
  const HexMesh m = graft(g, shrink);
  EXPECT_EQ(m.hex_count(), g.hex_count() + 12);
  const Topology tg = Topology::build(g), t = Topology::build(m);
  EXPECT_EQ(t.boundary_face_count(), tg.boundary_face_count() + 8);
  const FineDual dg = FineDual::build(tg), d = FineDual::build(t);
  ASSERT_EQ(d.sheet_count(), dg.sheet_count() + 1);
  std::size_t one_loop = 0;
  for (std::uint32_t s = 0; s < d.sheet_count(); ++s) one_loop += !d.sheet(s).closed && d.sheet(s).boundary_loops == 1;
  std::size_t one_loop_before = 0;
  for (std::uint32_t s = 0; s < dg.sheet_count(); ++s) {
    one_loop_before += !dg.sheet(s).closed && dg.sheet(s).boundary_loops == 1;
  }
  EXPECT_EQ(one_loop, one_loop_before + 1);
  const ValidationReport r = validate(m, t);
  EXPECT_TRUE(r.valid()) << format_summary(r);
  EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
  // The domain keeps its shape: every boundary vertex is still on a face of the box.
  for (std::uint32_t v = 0; v < m.vertex_count(); ++v) {
    if (!t.vertex_on_boundary(VertexId(v))) continue;
    const Point3 p = m.point(VertexId(v));
    const double gap = std::min({p.x, 4 - p.x, p.y, 4 - p.y, p.z, 2 - p.z});
    EXPECT_NEAR(gap, 0.0, 1e-12) << "vertex " << v;
  }
}

TEST(Graft, BallRegionAndRefusals) {
  const HexMesh g = make_grid(3, 3, 3);
  const auto shrink = hexes_under_boundary_ball(g, {1.5, 1.5, 3}, 0.6);  // the middle top quad
  EXPECT_EQ(std::count(shrink.begin(), shrink.end(), 1), 1);
  const HexMesh m = graft(g, shrink);
  EXPECT_EQ(m.hex_count(), 27u + 5);
  const Topology t = Topology::build(m);
  EXPECT_TRUE(validate(m, t).valid());
  EXPECT_THROW(graft(g, hexes_under_boundary_box(g, {10, 10, 10, 11, 11, 11})), std::invalid_argument);
  EXPECT_THROW(graft(g, std::vector<std::uint8_t>(27, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
