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
#include <vector>

#include "reference/common/csr.h"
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

// Whether FineDual::build keeps each sheet's and chord's hex list (sheet_hexes, chord_hexes: 8
// bytes per hex on a large mesh) or only their counts, for callers that never read the lists.
enum class DualHexLists : std::uint8_t { kKeep, kCountsOnly };

class FineDual {
 public:
  // Accessors take sheet ids below sheet_count() and chord ids below chord_count(), hex, face and
  // edge ids of the topology it was built from; none is range-checked (they run in every loop).
  // Requires a manifold topology: no hex with a repeated vertex, no face on three or more
  // hexes, every edge's hexes one fan. Throws InvalidMeshError naming the first offender
  // otherwise (require_manifold_topology). `progress` hears the fraction done after each step.
  // The FineDual views the topology's hex-face and hex-edge arrays (moving the Topology is
  // fine; it must outlive the FineDual): building from a temporary would dangle.
  static FineDual build(const Topology& topo, const detail::StepProgress& progress = {},
                        DualHexLists lists = DualHexLists::kKeep);
  static FineDual build(const Topology&& topo, const detail::StepProgress& progress = {},
                        DualHexLists lists = DualHexLists::kKeep) = delete;

  std::size_t sheet_count() const { return sheets_.size(); }
  const DualSheet& sheet(std::uint32_t s) const { return sheets_[s]; }
  // The hex lists: distinct and increasing for a sheet, in walking order for a chord. Throw
  // InternalError when built with DualHexLists::kCountsOnly (has_hex_lists() is false).
  bool has_hex_lists() const { return lists_ == DualHexLists::kKeep; }
  std::span<const HexId> sheet_hexes(std::uint32_t s) const { return hex_list(sheet_hexes_, s); }
  // A slot's class is its first element's: hex edge 4 * axis, hex face 2 * axis (reference_cell.h).
  std::uint32_t sheet_of_slot(HexId h, int axis) const { return sheet_of_edge_[hex_edges_[12 * h.value + 4 * axis]]; }
  std::uint32_t sheet_of_edge(EdgeId e) const { return sheet_of_edge_[e.value]; }

  std::size_t chord_count() const { return chords_.size(); }
  const DualChord& chord(std::uint32_t c) const { return chords_[c]; }
  std::span<const HexId> chord_hexes(std::uint32_t c) const { return hex_list(chord_hexes_, c); }
  std::uint32_t chord_of_slot(HexId h, int axis) const { return chord_of_face_[hex_faces_[6 * h.value + 2 * axis]]; }
  std::uint32_t chord_of_face(FaceId f) const { return chord_of_face_[f.value]; }

 private:
  friend class FineDualBuilder;
  // The class of each element only: a slot's is read through the topology's hex arrays, which
  // saves two arrays of 3 entries per hex (24 bytes per hex) on a large mesh.
  std::vector<std::uint32_t> sheet_of_edge_, chord_of_face_;
  std::span<const std::uint32_t> hex_edges_, hex_faces_;  // views of Topology::hex_edges(), hex_faces()
  std::vector<DualSheet> sheets_;
  std::vector<DualChord> chords_;
  detail::Csr<HexId> sheet_hexes_, chord_hexes_;  // empty with DualHexLists::kCountsOnly
  DualHexLists lists_ = DualHexLists::kKeep;
  std::span<const HexId> hex_list(const detail::Csr<HexId>& lists, std::uint32_t row) const;
};

}  // namespace hexproof
