#include "reference/report/sheets_report.h"

#include <cstdio>
#include <sstream>

namespace hexproof {
namespace {

nlohmann::json metrics_json(const SheetDecomposition::Metrics& m) {
  return {{"members", raw_ids(m.members)},
          {"diagonal", m.diagonal},
          {"frobenius", m.frobenius},
          {"off_diagonal_frobenius", m.off_diagonal_frobenius},
          {"score", m.score}};
}

}  // namespace

namespace {

void write_dual_sheet(JsonWriter& w, const FineDual& dual, std::uint32_t s) {
  const DualSheet& x = dual.sheet(s);
  w.begin_object();
  w.key("boundary_loops");
  w.value(x.boundary_loops);
  w.key("closed");
  w.value(x.closed);
  w.key("euler");
  w.value(x.euler);
  w.key("hex_count");
  w.value(x.hex_count);
  w.key("hexes");
  w.array(dual.sheet_hexes(s));
  w.key("hexes_crossed_three_times");
  w.value(x.hexes_crossed_three_times);
  w.key("hexes_crossed_twice");
  w.value(x.hexes_crossed_twice);
  w.key("id");
  w.value(s);
  w.key("orientable");
  w.value(x.orientable);
  w.key("ring");
  w.value(x.ring);
  w.key("self_intersecting");
  w.value(x.self_intersecting());
  w.end_object();
}

void write_dual_chord(JsonWriter& w, const FineDual& dual, std::uint32_t c) {
  const DualChord& x = dual.chord(c);
  w.begin_object();
  w.key("closed");
  w.value(x.closed);
  w.key("hexes");
  w.array(dual.chord_hexes(c));
  w.key("id");
  w.value(c);
  w.key("length");
  w.value(x.length);
  w.key("self_intersecting");
  w.value(x.self_intersecting);
  w.key("sheets");
  w.value(x.sheets);
  w.end_object();
}

}  // namespace

nlohmann::json dual_json(const FineDual& dual, bool lists, DeferredJson* deferred) {
  std::size_t self = 0, closed = 0, non_orientable = 0;
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) {
    const DualSheet& x = dual.sheet(s);
    self += x.self_intersecting();
    closed += x.closed;
    non_orientable += !x.orientable;
  }
  std::size_t closed_chords = 0;
  for (std::uint32_t c = 0; c < dual.chord_count(); ++c) closed_chords += dual.chord(c).closed;
  nlohmann::json out = {{"sheets", dual.sheet_count()},
                        {"chords", dual.chord_count()},
                        {"closed_sheets", closed},
                        {"self_intersecting_sheets", self},
                        {"non_orientable_sheets", non_orientable},
                        {"closed_chords", closed_chords}};
  if (lists) {
    // The writers run when the report is written: `dual` must outlive `deferred`.
    out["sheet_list"] = defer_list_or_build(deferred, dual.sheet_count(), [&dual](JsonWriter& w, std::size_t s) {
      write_dual_sheet(w, dual, static_cast<std::uint32_t>(s));
    });
    out["chord_list"] = defer_list_or_build(deferred, dual.chord_count(), [&dual](JsonWriter& w, std::size_t c) {
      write_dual_chord(w, dual, static_cast<std::uint32_t>(c));
    });
  }
  return out;
}

namespace {

// One sheet's entry (keys in sorted order); without `lists`, no links, side patches or visits,
// without `components` no components.
void write_sheet(JsonWriter& w, const SheetDecomposition& d, SheetId s, bool lists, bool components) {
  const BaseComplexSheets& sh = d.sheets();
  w.begin_object();
  if (components) {
    w.key("components");
    w.array(sh.components(s).raw());
  }
  w.key("i2");
  w.value(sh.i2(s));
  w.key("i3");
  w.value(sh.i3(s));
  w.key("id");
  w.value(s.value);
  if (lists) {
    w.key("links");
    w.array(sh.links(s).raw());
    w.key("side_patches");
    w.array(d.side_patches(s).raw());
  }
  w.key("simple");
  w.value(sh.simple(s));
  if (lists) {
    w.key("visits");
    w.begin_array();
    for (const SheetVisit& v : sh.visits(s)) {
      w.begin_object();
      w.key("component");
      w.value(v.component.value);
      w.key("multiplicity");
      w.value(v.multiplicity);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
}

void write_relation(JsonWriter& w, const SheetDecomposition& d, std::uint32_t r) {
  const SheetDecomposition::Relation& x = d.relations().list()[r];
  w.begin_object();
  write_relation_keys(w, d, r);
  w.key("p");
  w.value(d.matrix().p(r));
  w.key("shared_components");
  w.value(x.shared_cells);
  w.key("shared_side_patches");
  w.value(x.shared_sides);
  w.end_object();
}

}  // namespace

nlohmann::json relation_list_json(const SheetDecomposition& d) {
  return defer_list_or_build(nullptr, d.relations().list().size(), [&d](JsonWriter& w, std::size_t r) {
    write_relation(w, d, static_cast<std::uint32_t>(r));
  });
}

void add_sheet_sections(nlohmann::json& doc, const SheetDecomposition& d, bool lists, DeferredJson* deferred,
                        bool components) {
  const BaseComplexSheets& sh = d.sheets();
  std::size_t non_simple = 0;
  for (SheetId s : sh.sheet_ids()) non_simple += !sh.simple(s);
  nlohmann::json list =
      defer_list_or_build(deferred, sh.sheet_count(), [&d, lists, components](JsonWriter& w, std::size_t s) {
        write_sheet(w, d, SheetId(static_cast<std::uint32_t>(s)), lists, components);
      });
  doc["sheets"] = {{"count", sh.sheet_count()}, {"non_simple", non_simple}, {"list", std::move(list)}};

  std::size_t kinds[3] = {0, 0, 0};
  const SheetDecomposition::Relations& rel = d.relations();
  for (const SheetDecomposition::Relation& x : rel.list()) ++kinds[static_cast<int>(x.kind)];
  doc["relations"] = {
      {"count", rel.list().size()}, {"adjacent", kinds[0]}, {"intersecting", kinds[1]}, {"hybrid", kinds[2]}};
  if (lists) {
    doc["relations"]["list"] = defer_list_or_build(deferred, rel.list().size(), [&d](JsonWriter& w, std::size_t r) {
      write_relation(w, d, static_cast<std::uint32_t>(r));
    });
  }
  const SheetDecomposition::Main& m = d.main();
  doc["matrix"] = {{"size", sh.sheet_count()},
                   {"diagonal", m.all_metrics.diagonal},
                   {"entries", "relations.list[].m (symmetric; zero elsewhere)"}};
  nlohmann::json top = nlohmann::json::array();
  for (const auto& c : m.top) top.push_back({{"ids", raw_ids(c.members)}, {"score", c.score}});
  doc["main_sheets"] = {{"ids", raw_ids(m.main)},
                        {"count", m.main.size()},
                        {"matrix", metrics_json(m.main_metrics)},
                        {"candidates", m.candidate_count},
                        {"top", top}};
  doc["complexity"] = {{"all", m.all_metrics.frobenius},
                       {"main", m.main_metrics.frobenius},
                       {"off_diagonal", m.all_metrics.off_diagonal_frobenius},
                       {"main_off_diagonal", m.main_metrics.off_diagonal_frobenius},
                       {"effectiveness", m.effectiveness}};
  doc["profile"] = profile_name(d.profile());
}

std::string sheets_summary(const FineDual& dual, const SheetDecomposition& d) {
  std::ostringstream out;
  std::size_t self = 0;
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) self += dual.sheet(s).self_intersecting();
  out << "dual: " << dual.sheet_count() << " sheets (" << self << " self-intersecting), " << dual.chord_count()
      << " chords\n";
  const SheetDecomposition::Main& m = d.main();
  char line[256];
  std::snprintf(line, sizeof line,
                "base-complex sheets: %zu, main sheets: %zu, ||M||_F all %.4f, main %.4f, ||M - diag(M)||_F all "
                "%.4f, main %.4f, effectiveness %.1f%% (profile %s)\n",
                d.sheets().sheet_count(), m.main.size(), m.all_metrics.frobenius, m.main_metrics.frobenius,
                m.all_metrics.off_diagonal_frobenius, m.main_metrics.off_diagonal_frobenius, 100 * m.effectiveness,
                profile_name(d.profile()));
  out << line;
  std::string non_simple;
  for (SheetId s : d.sheets().sheet_ids()) {
    if (d.sheets().simple(s)) continue;
    non_simple += (non_simple.empty() ? "" : ", ") + std::string("sheet ") + std::to_string(s.value) + " (" +
                  std::to_string(d.sheets().i2(s)) + ", " + std::to_string(d.sheets().i3(s)) + ")";
  }
  out << "non-simple sheets (I2, I3): " << (non_simple.empty() ? "none" : non_simple) << "\n";
  return out.str();
}

}  // namespace hexproof
