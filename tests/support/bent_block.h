// The hand-worked shape of a block bent round one edge and glued to itself along it: 8 block
// corners on 6 distinct vertices, one identified link, 12 block edges on 11 links, and its two
// loop links named in the reason string. Shared by the self-touching and valence-6 fixtures.
#pragma once

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "reference/base_complex/base_complex.h"

namespace hexproof::testing {

inline void expect_bent_block(const BaseComplex& bc, ComponentId c) {
  const ComponentInfo& s = bc.component(c);
  EXPECT_EQ(s.kind, ComponentKind::kCube) << s.reason;
  EXPECT_EQ(s.block_corners, 8u);
  EXPECT_EQ(s.corners, 6u);
  EXPECT_TRUE(s.self_touching);
  EXPECT_FALSE(s.touches_itself);
  EXPECT_EQ(bc.identified_corners(c).size(), 2u);
  ASSERT_EQ(bc.identified_links(c).size(), 1u);
  EXPECT_EQ(bc.identified_patches(c).size(), 0u);
  EXPECT_EQ(bc.block_edges(c).size(), 12u);
  EXPECT_EQ(bc.component_links(c).size(), 11u);
  ASSERT_EQ(bc.loop_links(c).size(), 2u);
  for (LinkId l : bc.loop_links(c)) {
    EXPECT_NE(s.reason.find(std::to_string(l.value)), std::string::npos) << s.reason;
  }
}

}  // namespace hexproof::testing
