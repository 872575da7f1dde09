#include "validators/cause_checks.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Grid 2x1x1: vertices 0..11, x fastest; vertex 0 is at the origin.
TEST(CauseChecks, CoincidentVerticesAreWarningsNextToInvertedHexes) {
  HexMesh m = make_grid(2, 1, 1);
  const Topology clean_topo = Topology::build(m);
  const ValidationReport clean = validate(m, clean_topo);
  ASSERT_NE(clean.find("coincident_vertices"), nullptr);
  EXPECT_EQ(clean.find("coincident_vertices")->count, 0u);
  EXPECT_TRUE(clean.valid());
  // The far corner of the second hex written at the origin, where vertex 0 already is.
  const std::uint32_t far = m.hex(HexId(1))[6];
  for (int k = 0; k < 3; ++k) m.coords[3 * far + k] = 0;
  const Topology topo = Topology::build(m);
  const ValidationReport r = validate(m, topo);
  EXPECT_FALSE(r.valid());
  EXPECT_GE(r.find("inverted_hex")->count, 1u);
  const CheckResult* same = r.find("coincident_vertices");
  ASSERT_NE(same, nullptr);
  EXPECT_EQ(same->severity, Severity::kWarning);
  EXPECT_EQ(same->count, 2u);  // vertex 0 and the moved one
  EXPECT_EQ(same->examples[0], 0u);
  EXPECT_EQ(same->examples[1], far);
  EXPECT_EQ(r.find("hex_at_coincident_vertices")->count, 2u);  // hex 0 has vertex 0, hex 1 the moved one
}

TEST(CauseChecks, FarOutsideAndOffTheInputBoundary) {
  const HexMesh input = make_grid(2, 2, 2);
  HexMesh out = input;
  EXPECT_EQ(far_outside_check(out, bounding_box(input.coords)).count, 0u);
  out.coords[3 * 5] = 1e20;
  const CheckResult far = far_outside_check(out, bounding_box(input.coords));
  EXPECT_EQ(far.count, 1u);
  EXPECT_EQ(far.examples[0], 5u);
  // Moving a boundary vertex within its face keeps it on the boundary; moving it inward does not.
  HexMesh moved = input;
  const Topology itopo = Topology::build(input);
  EXPECT_EQ(moved_boundary_check(moved, itopo, input, itopo).count, 0u);
  moved.coords[3 * 1 + 0] += 0.1;  // vertex 1 (x = 1, y = 0, z = 0) slides along the y = 0 face
  EXPECT_EQ(moved_boundary_check(moved, Topology::build(moved), input, itopo).count, 0u);
  moved.coords[3 * 1 + 1] += 0.3;  // and now goes inside, off both faces it was on
  moved.coords[3 * 1 + 2] += 0.3;
  const Topology mtopo = Topology::build(moved);
  const CheckResult off = moved_boundary_check(moved, mtopo, input, itopo);
  EXPECT_EQ(off.count, 1u);
  EXPECT_EQ(off.examples[0], 1u);
}

}  // namespace
}  // namespace hexproof
