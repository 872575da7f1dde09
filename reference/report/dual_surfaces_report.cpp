#include "reference/report/dual_surfaces_report.h"

#include <sstream>

#include "reference/report/sheets_report.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

// Writers of one surface's entry, keys in sorted order (the order nlohmann's DOM would use).
void write_relations(JsonWriter& w, const ChordDecomposition& d, bool lists) {
  std::size_t kinds[3] = {0, 0, 0};
  for (const ChordDecomposition::Relation& r : d.relations().list()) ++kinds[static_cast<int>(r.kind)];
  w.begin_object();
  w.key("adjacent");
  w.value(kinds[0]);
  w.key("count");
  w.value(d.relations().list().size());
  w.key("hybrid");
  w.value(kinds[2]);
  w.key("intersecting");
  w.value(kinds[1]);
  if (lists) {
    w.key("list");
    w.begin_array();
    for (std::uint32_t r = 0; r < d.relations().list().size(); ++r) {
      w.begin_object();
      write_relation_keys(w, d, r);
      w.key("shared_side_links");
      w.value(d.relations().list()[r].shared_sides);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
}

// Each chord's skeleton: its polylines (in line order), each a list of [x, y, z] points.
void write_chord_list(JsonWriter& w, const DualSurfaceAnalysis& a) {
  const QuadChords& ch = a.chords().sheets();
  const ChordSkeletons& sk = a.skeletons();
  // Lines grouped by chord, in increasing line order within a chord.
  const Csr<std::uint32_t> chord_lines = Csr<std::uint32_t>::build(ch.sheet_count(), [&](auto emit) {
    for (std::uint32_t line = 0; line < sk.line_chord.size(); ++line) {
      if (sk.line_chord[line] < ch.sheet_count()) emit(sk.line_chord[line], line);
    }
  });
  w.begin_array();
  for (ChordId k : ch.sheet_ids()) {
    w.begin_object();
    w.key("components");
    w.array(ch.components(k).raw());
    w.key("i2");
    w.value(ch.i2(k));
    w.key("id");
    w.value(k.value);
    w.key("links");
    w.array(ch.links(k).raw());
    w.key("skeleton");
    w.begin_array();
    for (std::uint32_t line : chord_lines[k.value]) {
      w.begin_array();
      for (std::uint32_t p : sk.lines[line]) w.array(std::span<const double>(sk.points).subspan(3 * std::size_t{p}, 3));
      w.end_array();
    }
    w.end_array();
    w.end_object();
  }
  w.end_array();
}

void write_chords(JsonWriter& w, const DualSurfaceAnalysis& a, bool lists) {
  const ChordDecomposition& d = a.chords();
  const QuadChords& ch = d.sheets();
  const ChordDecomposition::Main& m = d.main();
  std::size_t non_simple = 0;
  for (ChordId k : ch.sheet_ids()) non_simple += !ch.simple(k);
  w.begin_object();
  w.key("complexity");
  w.begin_object();
  w.key("all");
  w.value(m.all_metrics.frobenius);
  w.key("effectiveness");
  w.value(m.effectiveness);
  w.key("main");
  w.value(m.main_metrics.frobenius);
  w.end_object();
  w.key("count");
  w.value(ch.sheet_count());
  if (lists) {
    w.key("diagonal");
    w.array(m.all_metrics.diagonal);
    w.key("list");
    write_chord_list(w, a);
  }
  w.key("main_chords");
  w.array(m.main);
  w.key("relations");
  write_relations(w, d, lists);
  w.key("self_intersecting");
  w.value(non_simple);
  w.end_object();
}

// One surface's entry, written as the walk reaches it (nothing of it is held in memory).
void write_dual_surface(JsonWriter& w, const DualSurfaceAnalysis& a, bool lists) {
  const DualSurface& dual = a.dual();
  const PolygonSurface& s = dual.surface;
  const QuadBaseComplex& q = a.complex();
  w.begin_object();
  w.key("base_complex_2d");
  w.begin_object();
  w.key("components");
  w.value(q.component_count());
  w.key("corners");
  w.value(q.corner_count());
  w.key("links");
  w.value(q.link_count());
  w.key("singular_vertices");
  w.value(q.singular_vertex_count());
  w.end_object();
  w.key("boundary_edges");
  w.value(s.boundary_edge_count());
  w.key("boundary_loops");
  w.value(s.boundary_loop_count());
  w.key("chords");
  write_chords(w, a, lists);
  w.key("complexity");
  w.value(a.complexity());
  w.key("crossings");
  w.value(dual.crossings);
  w.key("edges");
  w.value(s.edge_count());
  w.key("euler");
  w.value(s.euler_characteristic());
  w.key("faces");
  w.value(s.face_count());
  w.key("non_manifold_edges");
  w.value(dual.non_manifold_edges());
  w.key("orientable");
  w.value(s.orientable());
  w.key("pieces");
  w.value(s.piece_count());
  w.key("sheet");
  w.value(dual.sheet.value);
  w.key("unordered_components");
  w.array(dual.unordered_components);
  w.key("vertices");
  w.value(s.vertex_count());
  w.key("visits");
  w.value(dual.visits);
  w.end_object();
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
  nlohmann::json list = defer_list_or_build(deferred, duals.size(), [&duals, lists](JsonWriter& w, std::size_t k) {
    write_dual_surface(w, *duals[k], lists);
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
