#include "reference/report/dual_surfaces_report.h"

#include <sstream>

namespace hexproof {
namespace {

nlohmann::json chords_json(const DualSurfaceAnalysis& a, bool lists) {
  const SheetDecomposition& d = a.chords();
  const BaseComplexSheets& ch = d.sheets();
  const MainSelection& m = d.main();
  std::size_t kinds[3] = {0, 0, 0}, non_simple = 0;
  for (const ClassRelation& r : d.relations().list) ++kinds[static_cast<int>(r.kind)];
  for (std::uint32_t k = 0; k < ch.sheet_count(); ++k) non_simple += !ch.simple(k);
  nlohmann::json out = {
      {"count", ch.sheet_count()},
      {"self_intersecting", non_simple},
      {"relations",
       {{"count", d.relations().list.size()},
        {"adjacent", kinds[0]},
        {"intersecting", kinds[1]},
        {"hybrid", kinds[2]}}},
      {"main_chords", m.main},
      {"complexity",
       {{"all", m.all_metrics.frobenius}, {"main", m.main_metrics.frobenius}, {"effectiveness", m.effectiveness}}}};
  if (!lists) return out;
  nlohmann::json list = nlohmann::json::array();
  const ChordSkeletons& sk = a.skeletons();
  for (std::uint32_t k = 0; k < ch.sheet_count(); ++k) {
    nlohmann::json polylines = nlohmann::json::array();
    for (std::uint32_t line = 0; line < sk.line_chord.size(); ++line) {
      if (sk.line_chord[line] != k) continue;
      nlohmann::json pts = nlohmann::json::array();
      for (std::uint32_t p : sk.lines[line])
        pts.push_back({sk.points[3 * p], sk.points[3 * p + 1], sk.points[3 * p + 2]});
      polylines.push_back(std::move(pts));
    }
    list.push_back({{"id", k},
                    {"components", std::vector<std::uint32_t>(ch.components(k).begin(), ch.components(k).end())},
                    {"links", std::vector<std::uint32_t>(ch.links(k).begin(), ch.links(k).end())},
                    {"i2", ch.i2(k)},
                    {"skeleton", std::move(polylines)}});
  }
  out["list"] = std::move(list);
  nlohmann::json relations = nlohmann::json::array();
  for (std::size_t r = 0; r < d.relations().list.size(); ++r) {
    const ClassRelation& x = d.relations().list[r];
    relations.push_back({{"a", x.a},
                         {"b", x.b},
                         {"kind", relation_kind_name(x.kind)},
                         {"I", x.groups},
                         {"shared_side_links", x.shared_sides},
                         {"m", d.matrix().value(static_cast<std::uint32_t>(r))}});
  }
  out["relations"]["list"] = std::move(relations);
  out["diagonal"] = m.all_metrics.diagonal;
  return out;
}

// One surface's entry (small: built, written and dropped one at a time).
nlohmann::json dual_surface_json(const DualSurfaceAnalysis& a, bool lists) {
  const DualSurface& dual = a.dual();
  const PolygonSurface& s = dual.surface;
  const QuadBaseComplex& q = a.complex();
  return {{"sheet", dual.sheet},
          {"vertices", s.vertex_count()},
          {"edges", s.edge_count()},
                    {"faces", s.face_count()},
                    {"visits", dual.visits},
                    {"boundary_edges", s.boundary_edge_count()},
                    {"boundary_loops", s.boundary_loop_count()},
                    {"pieces", s.piece_count()},
                    {"euler", s.euler_characteristic()},
                    {"orientable", s.orientable()},
                    {"crossings", dual.crossings},
                    {"non_manifold_edges", dual.non_manifold_edges()},
                    {"unordered_components", dual.unordered_components},
                    {"base_complex_2d",
                     {{"singular_vertices", q.singular_vertex_count()},
                      {"corners", q.corner_count()},
                      {"links", q.link_count()},
                      {"components", q.component_count()}}},
                    {"chords", chords_json(a, lists)},
                    {"complexity", a.complexity()}};
}

}  // namespace

nlohmann::json dual_surfaces_json(const DualSurfaceAnalyses& duals, bool lists, DeferredJson* deferred) {
  std::size_t closed = 0, non_orientable = 0, crossing = 0, chords = 0;
  for (const auto& a : duals) {
    const PolygonSurface& s = a->dual().surface;
    closed += s.boundary_edge_count() == 0;
    non_orientable += !s.orientable();
    crossing += a->dual().crossings > 0;
    chords += a->chords().sheets().sheet_count();
  }
  nlohmann::json list = defer_or_build(deferred, [&duals, lists](JsonWriter& w) {
    w.begin_array();
    for (const auto& a : duals) w.value(dual_surface_json(*a, lists));
    w.end_array();
  });
  return {{"count", duals.size()},         {"closed", closed}, {"non_orientable", non_orientable},
          {"self_intersecting", crossing}, {"chords", chords}, {"list", std::move(list)}};
}

std::string dual_surfaces_summary(const DualSurfaceAnalyses& duals) {
  std::size_t closed = 0, crossing = 0, chords = 0, main_chords = 0;
  for (const auto& a : duals) {
    closed += a->dual().surface.boundary_edge_count() == 0;
    crossing += a->dual().crossings > 0;
    chords += a->chords().sheets().sheet_count();
    main_chords += a->chords().main().main.size();
  }
  std::ostringstream out;
  out << "dual surfaces: " << duals.size() << " (" << closed << " closed, " << crossing
      << " self-intersecting), chords: " << chords << ", main chords: " << main_chords << "\n";
  return out.str();
}

}  // namespace hexproof
