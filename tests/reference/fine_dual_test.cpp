#include "reference/dual/fine_dual.h"

#include <gtest/gtest.h>

#include "generators/grid.h"
#include "reference/common/parallel_classes.h"
#include "generators/polycube.h"
#include "generators/relabel.h"
#include "generators/revolve.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Every hex lies on exactly three sheet slots and three chord slots, and the chord through a
// hex along one axis lies on the sheets of the two other axes.
void expect_slot_invariants(const Topology& t, const FineDual& d) {
  std::vector<std::size_t> visits(d.chord_count(), 0);
  for (HexId h : t.hexes()) {
    for (int a = 0; a < 3; ++a) {
      const std::uint32_t c = d.chord_of_slot(h, a);
      ASSERT_LT(c, d.chord_count());
      ASSERT_LT(d.sheet_of_slot(h, a), d.sheet_count());
      std::array<std::uint32_t, 2> s = {d.sheet_of_slot(h, (a + 1) % 3), d.sheet_of_slot(h, (a + 2) % 3)};
      if (s[1] < s[0]) std::swap(s[0], s[1]);
      EXPECT_EQ(d.chord(c).sheets, s);
      ++visits[c];
    }
  }
  for (std::uint32_t c = 0; c < d.chord_count(); ++c) {
    EXPECT_EQ(d.chord(c).length, visits[c]);
    EXPECT_EQ(d.chord_hexes(c).size(), visits[c]);
    for (std::size_t i = 1; i < d.chord_hexes(c).size(); ++i) EXPECT_NE(d.chord_hexes(c)[i], d.chord_hexes(c)[i - 1]);
  }
}

// An nx x ny x nz grid: one planar sheet per layer (nx + ny + nz), each a disc meeting the
// boundary in one loop; one straight chord per column (ny nz + nx nz + nx ny).
TEST(FineDual, GridSheetsAreLayersChordsAreColumns) {
  const HexMesh m = make_grid(2, 3, 4);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  EXPECT_EQ(d.sheet_count(), 2u + 3 + 4);
  EXPECT_EQ(d.chord_count(), 3u * 4 + 2 * 4 + 2 * 3);
  for (std::uint32_t s = 0; s < d.sheet_count(); ++s) {
    const DualSheet& sh = d.sheet(s);
    EXPECT_FALSE(sh.closed);
    EXPECT_EQ(sh.boundary_loops, 1u);
    EXPECT_TRUE(sh.orientable);
    EXPECT_EQ(sh.euler, 1);
    EXPECT_FALSE(sh.ring);
    EXPECT_FALSE(sh.self_intersecting());
    EXPECT_EQ(sh.hex_count, sh.slot_count);
  }
  for (std::uint32_t c = 0; c < d.chord_count(); ++c) {
    EXPECT_FALSE(d.chord(c).closed);
    EXPECT_FALSE(d.chord(c).self_intersecting);
  }
  expect_slot_invariants(t, d);
}

// Ring of n blocks: the radial sheet and the vertical sheet go all the way round (annuli with
// two boundary loops: rings); each block has its own angular sheet (a disc). Chords: one
// closed chord around the ring, n radial and n vertical ones.
TEST(FineDual, RingHasTwoRingSheetsAndOneClosedChord) {
  const int n = 7;
  const HexMesh m = testing::hex_ring(n);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  EXPECT_EQ(d.sheet_count(), static_cast<std::size_t>(n + 2));
  std::size_t rings = 0, discs = 0;
  for (std::uint32_t s = 0; s < d.sheet_count(); ++s) {
    rings += d.sheet(s).ring;
    discs += d.sheet(s).euler == 1 && d.sheet(s).boundary_loops == 1;
  }
  EXPECT_EQ(rings, 2u);
  EXPECT_EQ(discs, static_cast<std::size_t>(n));
  EXPECT_EQ(d.chord_count(), static_cast<std::size_t>(2 * n + 1));
  std::size_t closed = 0;
  for (std::uint32_t c = 0; c < d.chord_count(); ++c) {
    if (d.chord(c).closed) {
      ++closed;
      EXPECT_EQ(d.chord(c).length, static_cast<std::uint32_t>(n));
    }
  }
  EXPECT_EQ(closed, 1u);
  expect_slot_invariants(t, d);
}

// Relabelling keeps the sheet and chord statistics.
TEST(FineDual, RelabellingKeepsSheetStatistics) {
  const HexMesh m = make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}}, 2);
  const Topology t = Topology::build(m);
  const FineDual a = FineDual::build(t);
  const HexMesh r = relabel(m, 99);
  const Topology tr = Topology::build(r);
  const FineDual b = FineDual::build(tr);
  ASSERT_EQ(a.sheet_count(), b.sheet_count());
  ASSERT_EQ(a.chord_count(), b.chord_count());
  auto stats = [](const FineDual& d) {
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::int64_t, bool>> v;
    for (std::uint32_t s = 0; s < d.sheet_count(); ++s) {
      v.emplace_back(d.sheet(s).hex_count, d.sheet(s).boundary_loops, d.sheet(s).euler, d.sheet(s).orientable);
    }
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(stats(a), stats(b));
  expect_slot_invariants(tr, b);
}

}  // namespace
}  // namespace hexproof

namespace hexproof {
namespace {

// One quarter turn glues the cross-section's row and column sheets into one sheet that crosses
// every swept hex twice; the per-step angular sheets are unaffected (one per step).
TEST(FineDual, QuarterTurnSweepGivesSelfIntersectingSheet) {
  const std::uint32_t steps = 8;
  const HexMesh m = revolve_square(1, steps, 1);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  EXPECT_EQ(d.sheet_count(), steps + 1);
  std::size_t self = 0;
  for (std::uint32_t s = 0; s < d.sheet_count(); ++s) {
    if (d.sheet(s).self_intersecting()) {
      ++self;
      EXPECT_EQ(d.sheet(s).hexes_crossed_twice, steps);
      EXPECT_EQ(d.sheet(s).hex_count, steps);
      EXPECT_EQ(d.sheet(s).slot_count, 2 * steps);
    }
  }
  EXPECT_EQ(self, 1u);
  expect_slot_invariants(t, d);
}

// Two quarter turns map each cross-section sheet onto itself reversed: two Moebius bands
// (Euler characteristic 0, one boundary loop, not orientable).
TEST(FineDual, HalfTurnSweepGivesMoebiusSheets) {
  const HexMesh m = revolve_square(1, 9, 2);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  std::size_t moebius = 0;
  for (std::uint32_t s = 0; s < d.sheet_count(); ++s) {
    const DualSheet& sh = d.sheet(s);
    if (!sh.orientable) {
      ++moebius;
      EXPECT_EQ(sh.euler, 0);
      EXPECT_EQ(sh.boundary_loops, 1u);
      EXPECT_FALSE(sh.ring);
    }
  }
  EXPECT_EQ(moebius, 2u);
  expect_slot_invariants(t, d);
}

// Without a turn the sweep is the plain ring: every sheet orientable, none self-intersecting.
TEST(FineDual, UntwistedSweepIsOrientable) {
  const HexMesh m = revolve_square(2, 6, 0);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  for (std::uint32_t s = 0; s < d.sheet_count(); ++s) {
    EXPECT_TRUE(d.sheet(s).orientable);
    EXPECT_FALSE(d.sheet(s).self_intersecting());
  }
  EXPECT_EQ(d.sheet_count(), 2u + 2 + 6);
}

// The FineDual keeps only the class of each edge and face and reads a slot's class through the
// topology's hex arrays: both must equal the full numbering (class of every slot and element)
// computed directly, on meshes with self-intersecting, Moebius, closed and relabelled sheets.
void expect_classes_match_full_numbering(const Topology& t, const FineDual& d) {
  const std::size_t nh = t.hex_count();
  const detail::ParallelClasses sheets =
      detail::parallel_class_ids(t.edge_count(), 3 * nh, [&](std::size_t slot, auto emit) {
        for (int k = 0; k < 4; ++k) emit(t.hex_edge(HexId(static_cast<std::uint32_t>(slot / 3)), 4 * static_cast<int>(slot % 3) + k).value);
      });
  const detail::ParallelClasses chords =
      detail::parallel_class_ids(t.face_count(), 3 * nh, [&](std::size_t slot, auto emit) {
        const HexId h(static_cast<std::uint32_t>(slot / 3));
        const int axis = static_cast<int>(slot % 3);
        emit(t.hex_face(h, 2 * axis).value);
        emit(t.hex_face(h, 2 * axis + 1).value);
      });
  ASSERT_EQ(sheets.class_count, d.sheet_count());
  ASSERT_EQ(chords.class_count, d.chord_count());
  for (HexId h : t.hexes()) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(d.sheet_of_slot(h, a), sheets.class_of_slot[3 * h.value + a]);
      EXPECT_EQ(d.chord_of_slot(h, a), chords.class_of_slot[3 * h.value + a]);
    }
  }
  for (EdgeId e : t.edges()) EXPECT_EQ(d.sheet_of_edge(e), sheets.class_of_element[e.value]);
  for (FaceId f : t.faces()) EXPECT_EQ(d.chord_of_face(f), chords.class_of_element[f.value]);
}

TEST(FineDual, SlotAndElementClassesMatchTheFullNumbering) {
  const std::vector<HexMesh> meshes = {
      make_grid(2, 3, 4),
      testing::hex_ring(5),
      revolve_square(1, 8, 1),
      revolve_square(2, 9, 2),
      relabel(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}}, 2), 7),
  };
  for (const HexMesh& m : meshes) {
    const Topology t = Topology::build(m);
    expect_classes_match_full_numbering(t, FineDual::build(t));
  }
}

// Built without its hex lists, the fine dual has the same counts (hexes of each sheet, length
// of each chord, self-intersections) and refuses to hand out the lists.
TEST(FineDual, CountsOnlyKeepsEveryCount) {
  for (const HexMesh& m : {revolve_square(1, 8, 1), revolve_square(2, 9, 2), testing::hex_ring(6), make_grid(2, 3, 4)}) {
    const Topology t = Topology::build(m);
    const FineDual full = FineDual::build(t);
    const FineDual counts = FineDual::build(t, {}, DualHexLists::kCountsOnly);
    EXPECT_TRUE(full.has_hex_lists());
    EXPECT_FALSE(counts.has_hex_lists());
    ASSERT_EQ(counts.sheet_count(), full.sheet_count());
    ASSERT_EQ(counts.chord_count(), full.chord_count());
    for (std::uint32_t s = 0; s < full.sheet_count(); ++s) {
      const DualSheet &a = full.sheet(s), &b = counts.sheet(s);
      EXPECT_EQ(b.hex_count, a.hex_count);
      EXPECT_EQ(b.hex_count, full.sheet_hexes(s).size());
      EXPECT_EQ(b.slot_count, a.slot_count);
      EXPECT_EQ(b.hexes_crossed_twice, a.hexes_crossed_twice);
      EXPECT_EQ(b.euler, a.euler);
      EXPECT_EQ(b.orientable, a.orientable);
      EXPECT_EQ(b.boundary_loops, a.boundary_loops);
    }
    for (std::uint32_t c = 0; c < full.chord_count(); ++c) {
      EXPECT_EQ(counts.chord(c).length, full.chord(c).length);
      EXPECT_EQ(counts.chord(c).closed, full.chord(c).closed);
      EXPECT_EQ(counts.chord(c).sheets, full.chord(c).sheets);
      EXPECT_EQ(counts.chord(c).self_intersecting, full.chord(c).self_intersecting);
    }
    expect_classes_match_full_numbering(t, counts);
    EXPECT_THROW((void)counts.sheet_hexes(0), std::logic_error);
    EXPECT_THROW((void)counts.chord_hexes(0), std::logic_error);
  }
}

// A slot's class is read through the topology's arrays: moving the Topology (its arrays stay
// where they are) keeps the FineDual valid.
TEST(FineDual, StaysValidWhenItsTopologyMoves) {
  const HexMesh m = revolve_square(1, 8, 1);
  Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  const Topology moved = std::move(t);
  expect_classes_match_full_numbering(moved, d);
  expect_slot_invariants(moved, d);
}

}  // namespace
}  // namespace hexproof
