#include "reference/export/explorer_fine_dual.h"

#include "reference/export/fine_sheet_quads.h"
#include "reference/export/hex_centre.h"
#include "reference/mesh/reference_cell.h"

namespace hexproof {
namespace {

void add_edges(const Topology& topo, const FineDual& dual, ExplorerFineDualArrays& a) {
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    const EdgeId id(e);
    if (!topo.edge_on_boundary(id) || topo.edge_fan(id).empty()) continue;
    const FanSlot slot = topo.edge_fan(id)[0];
    a.edge_ids.push_back(e);
    for (VertexId v : topo.edge_vertices(id)) a.edge_ends.push_back(v);
    a.edge_sheet.push_back(dual.sheet_of_edge(id));
    a.edge_chord.push_back(dual.chord_of_slot(slot.hex(), cell::edge_axis(slot.local_edge())));
  }
}

void add_sheets_and_chords(const HexMesh& mesh, const FineDual& dual, ExplorerFineDualArrays& a) {
  std::vector<double> buffer;
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) {
    buffer.clear();
    append_fine_sheet_quads(mesh, dual, s, buffer);
    for (double x : buffer) a.sheet_quads.push_back(static_cast<float>(x));
    a.sheet_quad_offsets.push_back(static_cast<std::uint32_t>(a.sheet_quads.size() / 12));
  }
  for (std::uint32_t c = 0; c < dual.chord_count(); ++c) {
    const auto hexes = dual.chord_hexes(c);
    for (HexId h : hexes) detail::append_hex_centre(a.chord_points, mesh, h);
    if (dual.chord(c).closed && !hexes.empty()) detail::append_hex_centre(a.chord_points, mesh, hexes[0]);
    a.chord_offsets.push_back(static_cast<std::uint32_t>(a.chord_points.size() / 3));
  }
  a.carried = true;
}

}  // namespace

ExplorerFineDualArrays explorer_fine_dual_arrays(const HexMesh& mesh, const Topology& topo, const FineDual& dual) {
  ExplorerFineDualArrays a;
  add_edges(topo, dual, a);
  if (mesh.hex_count() <= kExplorerFineDualHexLimit) add_sheets_and_chords(mesh, dual, a);
  return a;
}

}  // namespace hexproof
