#include "reference/export/explorer_constraints.h"

#include <algorithm>

#include "reference/export/fine_sheet_quads.h"
#include "reference/export/hex_centre.h"

namespace hexproof {
namespace {

void add_faces(const Topology& topo, const FineDual& dual, const BoundaryFeatures& ft, ExplorerConstraintArrays& a) {
  for (FaceId f : ft.boundary_faces) {
    a.face_surface.push_back(ft.surface_of_face[f.value]);
    a.face_sheet.push_back(capturing_sheet(topo, dual, f));
  }
}

void add_curves_and_vertices(const HexMesh& mesh, const Topology& topo, const BoundaryFeatures& ft,
                             ExplorerConstraintArrays& a) {
  for (std::size_t c = 0; c < ft.curves.chains.size(); ++c) {
    for (EdgeId e : ft.curves.edges[c])
      for (VertexId v : topo.edge_vertices(e)) a.curve_ends.push_back(v);
    a.curve_offsets.push_back(static_cast<std::uint32_t>(a.curve_ends.size() / 2));
  }
  for (VertexId v : ft.vertices) {
    a.vertices.push_back(v);
    for (std::uint32_t h : topo.vertex_hexes(v)) detail::append_hex_centre(a.vertex_hex_centres, mesh, HexId(h));
    a.vertex_hex_offsets.push_back(static_cast<std::uint32_t>(a.vertex_hex_centres.size() / 3));
  }
}

void add_chords(const HexMesh& mesh, const FineDual& dual, const ConstraintReport& r, ExplorerConstraintArrays& a) {
  for (const CurveCapture& c : r.curves) a.chord_ids.insert(a.chord_ids.end(), c.chords.begin(), c.chords.end());
  std::sort(a.chord_ids.begin(), a.chord_ids.end());
  a.chord_ids.erase(std::unique(a.chord_ids.begin(), a.chord_ids.end()), a.chord_ids.end());
  for (std::uint32_t c : a.chord_ids) {
    const auto hexes = dual.chord_hexes(c);
    for (HexId h : hexes) detail::append_hex_centre(a.chord_points, mesh, h);
    if (dual.chord(c).closed && !hexes.empty()) detail::append_hex_centre(a.chord_points, mesh, hexes[0]);
    a.chord_offsets.push_back(static_cast<std::uint32_t>(a.chord_points.size() / 3));
  }
}

void add_sheets(const HexMesh& mesh, const FineDual& dual, const ConstraintReport& r, std::size_t quad_budget,
                ExplorerConstraintArrays& a) {
  std::vector<std::uint32_t> capturing;
  for (const SurfaceCapture& s : r.surfaces) capturing.insert(capturing.end(), s.sheets.begin(), s.sheets.end());
  std::sort(capturing.begin(), capturing.end());
  capturing.erase(std::unique(capturing.begin(), capturing.end()), capturing.end());
  std::size_t quads = 0;
  std::vector<double> buffer;
  for (std::uint32_t s : capturing) {
    const std::size_t n = dual.sheet(s).slot_count;
    if (quads + n > quad_budget) continue;
    quads += n;
    buffer.clear();
    append_fine_sheet_quads(mesh, dual, s, buffer);
    for (double x : buffer) a.sheet_quads.push_back(static_cast<float>(x));
    a.sheet_ids.push_back(s);
    a.sheet_quad_offsets.push_back(static_cast<std::uint32_t>(a.sheet_quads.size() / 12));
  }
}

}  // namespace

ExplorerConstraintArrays explorer_constraint_arrays(const HexMesh& mesh, const Topology& topo, const FineDual& dual,
                                                    const ConstraintReport& report, std::size_t quad_budget) {
  ExplorerConstraintArrays a;
  add_faces(topo, dual, report.features, a);
  add_curves_and_vertices(mesh, topo, report.features, a);
  add_chords(mesh, dual, report, a);
  add_sheets(mesh, dual, report, quad_budget, a);
  return a;
}

}  // namespace hexproof
