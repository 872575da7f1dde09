#include "properties/dual_surface_properties.h"

#include <algorithm>

namespace hexproof::properties {
namespace {
std::string sheet_name(const DualSurface& d) { return "dual surface of sheet " + std::to_string(d.sheet.value); }

bool manifold(const PolygonSurface& s) {
  if (s.non_manifold_edge_count() != 0) return false;
  for (SurfaceVertexId v : s.vertices()) {
    std::size_t boundary = 0;
    for (std::uint32_t e : s.vertex_edges(v)) boundary += s.edge_on_boundary(SurfaceEdgeId(e));
    const std::size_t faces = s.vertex_faces(v).size(), edges = s.vertex_edges(v).size();
    if (faces == 0) return false;  // a vertex of no face: the surface is not complete there
    if (boundary == 0 ? edges != faces : (boundary != 2 || edges != faces + 1)) return false;
  }
  return true;
}
}  // namespace

std::string dual_faces_match_visits(const BaseComplexSheets& sheets, const DualSurface& dual) {
  std::uint32_t visits = 0;
  for (const SheetVisit& v : sheets.visits(dual.sheet)) visits += v.multiplicity;
  const std::size_t faces = dual.surface.face_count() + dual.unordered_components.size();
  if (visits != dual.visits || faces != visits)
    return sheet_name(dual) + ": " + std::to_string(visits) + " visits but " + std::to_string(dual.visits) +
           " counted and " + std::to_string(faces) + " faces (with unordered visits)";
  return {};
}

std::string dual_crossings_match_intersections(const BaseComplexSheets& sheets, const DualSurface& dual) {
  const std::uint32_t expected = sheets.i2(dual.sheet) + 3 * sheets.i3(dual.sheet);
  if (dual.crossings != expected)
    return sheet_name(dual) + ": " + std::to_string(dual.crossings) +
           " crossings, expected I2 + 3 I3 = " + std::to_string(expected);
  return {};
}

std::string dual_boundary_matches_sheet(const Topology& topo, const BaseComplex& bc, const BaseComplexSheets& sheets,
                                        const DualSurface& dual) {
  const auto links = sheets.links(dual.sheet);
  const bool reaches = std::any_of(links.begin(), links.end(),
                                   [&](LinkId l) { return topo.edge_on_boundary(bc.link_edges(l)[0]); });
  const bool has_boundary = dual.surface.boundary_edge_count() > 0;
  if (dual.unordered_components.empty() && reaches != has_boundary)
    return sheet_name(dual) + (reaches ? " has a boundary link but no boundary edge"
                                       : " has boundary edges but no link on the mesh boundary");
  return {};
}

std::string dual_euler_consistent(const DualSurface& dual) {
  const PolygonSurface& s = dual.surface;
  if (!manifold(s)) return {};
  const std::int64_t chi = s.euler_characteristic();
  const auto bound =
      2 * static_cast<std::int64_t>(s.piece_count()) - static_cast<std::int64_t>(s.boundary_loop_count());
  if (chi > bound)
    return sheet_name(dual) + ": chi = " + std::to_string(chi) +
           " exceeds 2 * pieces - boundary loops = " + std::to_string(bound);
  if (s.orientable() && (bound - chi) % 2 != 0)
    return sheet_name(dual) + ": orientable but 2 * pieces - b - chi = " + std::to_string(bound - chi) + " is odd";
  return {};
}

std::string quad_valences_match_euler(const PolygonSurface& s) {
  for (std::uint32_t f = 0; f < s.face_count(); ++f) {
    if (s.face_vertices(f).size() != 4) return {};
  }
  if (!manifold(s)) return {};
  std::int64_t sum = 0;
  for (SurfaceVertexId v : s.vertices()) {
    bool boundary = false;
    for (std::uint32_t e : s.vertex_edges(v)) boundary |= s.edge_on_boundary(SurfaceEdgeId(e));
    sum += (boundary ? 2 : 4) - static_cast<std::int64_t>(s.vertex_faces(v).size());
  }
  if (sum != 4 * s.euler_characteristic())
    return "valence defect sum " + std::to_string(sum) + " != 4 chi = " + std::to_string(4 * s.euler_characteristic());
  return {};
}

std::string chords_cover_quad_slots(const DualSurfaceAnalysis& a) {
  const QuadBaseComplex& q = a.complex();
  const QuadChords& chords = a.chords().sheets();
  for (QuadComponentId c : q.components()) {
    for (std::uint32_t d = 0; d < q.component_directions(c); ++d) {
      const bool has_links = !q.component_direction_links(c, d).empty();
      const bool has_chord = chords.sheet_of(c, d).valid();
      if (has_links != has_chord)
        return sheet_name(a.dual()) + ": 2D component " + std::to_string(c.value) + " direction " + std::to_string(d) +
               (has_links ? " has links but no chord" : " has a chord but no links");
    }
  }
  for (std::uint32_t line = 0; line < a.skeletons().line_chord.size(); ++line) {
    if (a.skeletons().line_chord[line] >= chords.sheet_count())
      return sheet_name(a.dual()) + ": skeleton polyline of an unknown chord";
    if (a.skeletons().lines[line].size() < 2) return sheet_name(a.dual()) + ": skeleton polyline with one point";
  }
  return {};
}

}  // namespace hexproof::properties
