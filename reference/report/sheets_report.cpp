#include "reference/report/sheets_report.h"

#include <cstdio>
#include <sstream>

namespace hexproof {
namespace {

std::vector<std::uint32_t> to_vector(std::span<const std::uint32_t> s) { return {s.begin(), s.end()}; }

nlohmann::json metrics_json(const SubsetMetrics& m) {
  return {{"members", m.members},
          {"diagonal", m.diagonal},
          {"frobenius", m.frobenius},
          {"off_diagonal_frobenius", m.off_diagonal_frobenius},
          {"score", m.score}};
}

}  // namespace

nlohmann::json dual_json(const FineDual& dual, bool lists) {
  nlohmann::json sheets = nlohmann::json::array();
  std::size_t self = 0, closed = 0, non_orientable = 0;
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) {
    const DualSheet& x = dual.sheet(s);
    self += x.self_intersecting();
    closed += x.closed;
    non_orientable += !x.orientable;
    if (!lists) continue;
    nlohmann::json hexes = nlohmann::json::array();
    for (HexId h : dual.sheet_hexes(s)) hexes.push_back(h.value);
    sheets.push_back({{"id", s},
                      {"hex_count", x.hex_count},
                      {"closed", x.closed},
                      {"boundary_loops", x.boundary_loops},
                      {"self_intersecting", x.self_intersecting()},
                      {"hexes_crossed_twice", x.hexes_crossed_twice},
                      {"hexes_crossed_three_times", x.hexes_crossed_three_times},
                      {"orientable", x.orientable},
                      {"ring", x.ring},
                      {"euler", x.euler},
                      {"hexes", hexes}});
  }
  nlohmann::json chords = nlohmann::json::array();
  std::size_t closed_chords = 0;
  for (std::uint32_t c = 0; c < dual.chord_count(); ++c) {
    const DualChord& x = dual.chord(c);
    closed_chords += x.closed;
    if (!lists) continue;
    nlohmann::json hexes = nlohmann::json::array();
    for (HexId h : dual.chord_hexes(c)) hexes.push_back(h.value);
    chords.push_back({{"id", c},
                      {"closed", x.closed},
                      {"self_intersecting", x.self_intersecting},
                      {"length", x.length},
                      {"sheets", x.sheets},
                      {"hexes", hexes}});
  }
  nlohmann::json out = {{"sheets", dual.sheet_count()},
                        {"chords", dual.chord_count()},
                        {"closed_sheets", closed},
                        {"self_intersecting_sheets", self},
                        {"non_orientable_sheets", non_orientable},
                        {"closed_chords", closed_chords}};
  if (lists) {
    out["sheet_list"] = std::move(sheets);
    out["chord_list"] = std::move(chords);
  }
  return out;
}

namespace {

// One sheet's entry; without `lists`, no links, side patches or visits.
nlohmann::json sheet_json(const SheetDecomposition& d, std::uint32_t s, bool lists) {
  const BaseComplexSheets& sh = d.sheets();
  nlohmann::json x = {{"id", s},
                      {"components", to_vector(sh.components(s))},
                      {"i2", sh.i2(s)},
                      {"i3", sh.i3(s)},
                      {"simple", sh.simple(s)}};
  if (!lists) return x;
  nlohmann::json visits = nlohmann::json::array();
  for (const SheetVisit& v : sh.visits(s)) visits.push_back({{"component", v.component}, {"multiplicity", v.multiplicity}});
  x["visits"] = std::move(visits);
  x["links"] = to_vector(sh.links(s));
  x["side_patches"] = to_vector(d.side_patches(s));
  return x;
}

nlohmann::json relation_json(const SheetDecomposition& d, std::uint32_t r) {
  const ClassRelation& x = d.relations().list[r];
  return {{"a", x.a},
          {"b", x.b},
          {"kind", relation_kind_name(x.kind)},
          {"shared_components", x.shared_cells},
          {"I", x.groups},
          {"shared_side_patches", x.shared_sides},
          {"p", d.matrix().p(r)},
          {"m", d.matrix().value(r)}};
}

}  // namespace

void add_sheet_sections(nlohmann::json& doc, const SheetDecomposition& d, bool lists, DeferredJson* deferred) {
  const BaseComplexSheets& sh = d.sheets();
  std::size_t non_simple = 0;
  for (std::uint32_t s = 0; s < sh.sheet_count(); ++s) non_simple += !sh.simple(s);
  nlohmann::json list = defer_or_build(deferred, [&d, lists](JsonWriter& w) {
    w.begin_array();
    for (std::uint32_t s = 0; s < d.sheets().sheet_count(); ++s) w.value(sheet_json(d, s, lists));
    w.end_array();
  });
  doc["sheets"] = {{"count", sh.sheet_count()}, {"non_simple", non_simple}, {"list", std::move(list)}};

  std::size_t kinds[3] = {0, 0, 0};
  const ClassRelations& rel = d.relations();
  for (const ClassRelation& x : rel.list) ++kinds[static_cast<int>(x.kind)];
  doc["relations"] = {
      {"count", rel.list.size()}, {"adjacent", kinds[0]}, {"intersecting", kinds[1]}, {"hybrid", kinds[2]}};
  if (lists) {
    doc["relations"]["list"] = defer_or_build(deferred, [&d](JsonWriter& w) {
      w.begin_array();
      for (std::uint32_t r = 0; r < d.relations().list.size(); ++r) w.value(relation_json(d, r));
      w.end_array();
    });
  }
  const MainSelection& m = d.main();
  doc["matrix"] = {{"size", sh.sheet_count()},
                   {"diagonal", m.all_metrics.diagonal},
                   {"entries", "relations.list[].m (symmetric; zero elsewhere)"}};
  nlohmann::json top = nlohmann::json::array();
  for (const RankedCandidate& c : m.top) top.push_back({{"ids", c.members}, {"score", c.score}});
  doc["main_sheets"] = {{"ids", m.main},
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
  const MainSelection& m = d.main();
  char line[256];
  std::snprintf(line, sizeof line,
                "base-complex sheets: %zu, main sheets: %zu, ||M||_F all %.4f, main %.4f, ||M - diag(M)||_F all "
                "%.4f, main %.4f, effectiveness %.1f%% (profile %s)\n",
                d.sheets().sheet_count(), m.main.size(), m.all_metrics.frobenius, m.main_metrics.frobenius,
                m.all_metrics.off_diagonal_frobenius, m.main_metrics.off_diagonal_frobenius, 100 * m.effectiveness,
                profile_name(d.profile()));
  out << line;
  std::string non_simple;
  for (std::uint32_t s = 0; s < d.sheets().sheet_count(); ++s) {
    if (d.sheets().simple(s)) continue;
    non_simple += (non_simple.empty() ? "" : ", ") + std::string("sheet ") + std::to_string(s) + " (" +
                  std::to_string(d.sheets().i2(s)) + ", " + std::to_string(d.sheets().i3(s)) + ")";
  }
  out << "non-simple sheets (I2, I3): " << (non_simple.empty() ? "none" : non_simple) << "\n";
  return out.str();
}

}  // namespace hexproof
