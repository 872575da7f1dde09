// The dual of the hex mesh itself ([SJ08] §2.1): sheets are layers of hexes (classes
// of mesh edges under "opposite sides of a quad"), chords are stacks of hexes (classes of
// faces under "opposite in a hex"), and each hex is the centroid where three sheet slots meet.
//
// A slot is (hex, local axis): the sheet slot crosses the hex perpendicular to that axis, the
// chord slot runs through it along that axis.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "reference/common/csr.h"
#include "reference/common/parallel_classes.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"

namespace hexproof {

struct DualSheet {
  std::uint32_t edge_count = 0;  // mesh edges of the sheet (vertices of its dual surface)
  std::uint32_t slot_count = 0;  // hex crossings (quads of its dual surface)
  std::uint32_t hex_count = 0;   // distinct hexes
  std::uint32_t hexes_crossed_twice = 0;
  std::uint32_t hexes_crossed_three_times = 0;
  bool closed = false;               // no boundary edge: the sheet never meets the boundary
  std::uint32_t boundary_loops = 0;  // loops it draws on the boundary surface
  bool orientable = true;
  std::int64_t euler = 0;  // Euler characteristic of its dual surface
  bool ring = false;       // dual surface is an annulus (orientable, chi 0, 2 loops)
  bool self_intersecting() const { return hexes_crossed_twice + hexes_crossed_three_times > 0; }
};

struct DualChord {
  bool closed = false;
  bool self_intersecting = false;         // passes through some hex along two axes
  std::uint32_t length = 0;               // hex visits
  std::array<std::uint32_t, 2> sheets{};  // the two sheets it lies on, smaller first
};

class FineDual {
 public:
  // Accessors take sheet ids below sheet_count() and chord ids below chord_count(), hex, face and
  // edge ids of the topology it was built from; none is range-checked (they run in every loop).
  // Requires a manifold topology: no hex with a repeated vertex, no face on three or more
  // hexes, every edge's hexes one fan. Throws InvalidMeshError naming the first offender
  // otherwise (require_manifold_topology). `progress` hears the fraction done after each step.
  static FineDual build(const Topology& topo, const detail::StepProgress& progress = {});

  std::size_t sheet_count() const { return sheets_.size(); }
  const DualSheet& sheet(std::uint32_t s) const { return sheets_[s]; }
  std::span<const HexId> sheet_hexes(std::uint32_t s) const { return sheet_hexes_[s]; }  // distinct, increasing
  std::uint32_t sheet_of_slot(HexId h, int axis) const { return sheet_classes_.class_of_slot[3 * h.value + axis]; }
  std::uint32_t sheet_of_edge(EdgeId e) const { return sheet_classes_.class_of_element[e.value]; }

  std::size_t chord_count() const { return chords_.size(); }
  const DualChord& chord(std::uint32_t c) const { return chords_[c]; }
  std::span<const HexId> chord_hexes(std::uint32_t c) const { return chord_hexes_[c]; }  // walking order
  std::uint32_t chord_of_slot(HexId h, int axis) const { return chord_classes_.class_of_slot[3 * h.value + axis]; }
  std::uint32_t chord_of_face(FaceId f) const { return chord_classes_.class_of_element[f.value]; }

 private:
  friend class FineDualBuilder;
  detail::ParallelClasses sheet_classes_, chord_classes_;
  std::vector<DualSheet> sheets_;
  std::vector<DualChord> chords_;
  detail::Csr<HexId> sheet_hexes_, chord_hexes_;
};

}  // namespace hexproof
