// What the explorer's fine-dual view draws ([Xu18] §5, [SJ08] §2.1): for every boundary edge of
// the mesh, the fine sheet dual to it and the chord that crosses that sheet at the edge's hex (the
// column of hexes along the edge's direction); and, on meshes small enough, every fine sheet's
// dual surface and every chord's polyline, so a click on a boundary edge can show both.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof {

// Fine sheets and chords are carried up to this many hexes (3 mid-quads and 3 chord visits per
// hex, about 180 bytes per hex before compression); beyond, only the per-edge ids.
inline constexpr std::size_t kExplorerFineDualHexLimit = 20000;

struct ExplorerFineDualArrays {
  std::vector<std::uint32_t> edge_ids;     // boundary edges, increasing id
  std::vector<VertexId> edge_ends;         // 2 per edge
  std::vector<std::uint32_t> edge_sheet;   // FineDual sheet of each edge
  std::vector<std::uint32_t> edge_chord;   // FineDual chord crossing that sheet at the edge
  bool carried = false;                    // the two lists below are filled
  std::vector<std::uint32_t> sheet_quad_offsets{0};  // per fine sheet: CSR over quads
  std::vector<float> sheet_quads;                    // 12 per quad
  std::vector<std::uint32_t> chord_offsets{0};       // per chord: CSR over polyline points
  std::vector<float> chord_points;                   // hex centres, a closed chord repeats its first
};

ExplorerFineDualArrays explorer_fine_dual_arrays(const HexMesh& mesh, const Topology& topo, const FineDual& dual);

}  // namespace hexproof
