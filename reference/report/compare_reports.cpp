#include "reference/report/compare_reports.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

using Json = nlohmann::json;
using IdSet = std::vector<std::uint64_t>;  // sorted

const Json* at(const Json& doc, std::initializer_list<const char*> path) {
  const Json* j = &doc;
  for (const char* k : path) {
    if (!j->is_object() || !j->contains(k)) return nullptr;
    j = &(*j)[k];
  }
  return j;
}

std::string path_name(std::initializer_list<const char*> path) {
  std::string s;
  for (const char* k : path) s += (s.empty() ? "" : ".") + std::string(k);
  return s;
}

class Comparer {
 public:
  Comparer(const Json& ref, const Json& other, const CompareOptions& o, ReportComparison& out)
      : ref_(ref), other_(other), o_(o), out_(out) {}

  // Whether `key` is to be compared at all (a list is also wanted when a key below it is).
  bool wanted(const std::string& key) const {
    for (const std::string& s : o_.ignore)
      if (key_selected(key, s)) return false;
    if (o_.keys.empty()) return true;
    for (const std::string& s : o_.keys)
      if (key_selected(key, s) || key_selected(s, key)) return true;
    return false;
  }
  // Whether the user named `key` (or a key above it) with --keys: then the other must have it.
  bool required(const std::string& key) const {
    for (const std::string& s : o_.keys)
      if (key_selected(key, s)) return true;
    return false;
  }
  // False (and the key noted) when the other report lacks what the reference has.
  bool present_in_other(const std::string& key, const Json* theirs, const std::string& reference_has) {
    if (theirs) return true;
    if (required(key)) {
      ++out_.compared;
      differ(key, "missing (reference has " + reference_has + ")");
    } else {
      out_.not_compared.push_back(key);
    }
    return false;
  }

  void differ(const std::string& key, const std::string& text, std::optional<double> a = {},
              std::optional<double> b = {}) {
    out_.items.push_back({key, text, a, b});
  }

  void number(std::initializer_list<const char*> path) {
    const std::string key = path_name(path);
    const Json* a = at(ref_, path);
    const Json* b = at(other_, path);
    if (!a || !wanted(key)) return;  // not in the reference, or not asked for: nothing to compare
    if (!present_in_other(key, b, a->dump())) return;
    ++out_.compared;
    std::optional<double> x, y;
    if (a->is_number()) x = a->get<double>();
    if (b->is_number()) y = b->get<double>();
    const std::string text = "reference " + a->dump() + ", other " + b->dump();
    if (a->is_number_integer() && b->is_number_integer()) {
      if (*a != *b) differ(key, text, x, y);
    } else if (x && y) {
      if (std::abs(*x - *y) > o_.tolerance * std::max({1.0, std::abs(*x), std::abs(*y)})) differ(key, text, x, y);
    } else if (*a != *b) {
      differ(key, text, x, y);
    }
  }

  // Sets of id sets, from list[*][field]; returns them keyed to their list ids.
  static std::map<IdSet, std::vector<std::uint64_t>> sets(const Json* list, const char* field, const char* id = "id") {
    std::map<IdSet, std::vector<std::uint64_t>> out;
    if (!list || !list->is_array()) return out;
    for (const Json& item : *list) {
      if (!item.contains(field)) continue;
      IdSet s;
      for (const Json& x : item[field]) {
        if (x.is_array()) {  // an edge as a vertex pair: order-free key
          if (x.size() != 2) throw InputError(std::string("a report lists an edge that is not a vertex pair in ") + field);
          const auto a = x[0].get<std::uint64_t>(), b = x[1].get<std::uint64_t>();
          s.push_back(std::min(a, b) * 0x100000000ull + std::max(a, b));
        } else {
          s.push_back(x.get<std::uint64_t>());
        }
      }
      std::sort(s.begin(), s.end());
      out[s].push_back(item.contains(id) ? item.at(id).get<std::uint64_t>() : out.size());
    }
    return out;
  }

  // Matches two families of entities by their sets; returns reference id -> other id. With
  // `record` false only the correspondence is wanted (the list itself is not compared).
  std::map<std::uint64_t, std::uint64_t> match(const std::string& key, const char* how,
                                               const std::map<IdSet, std::vector<std::uint64_t>>& a,
                                               const std::map<IdSet, std::vector<std::uint64_t>>& b,
                                               bool record = true) {
    std::map<std::uint64_t, std::uint64_t> mapping;
    std::size_t missing = 0, extra = 0;
    for (const auto& [set, ids] : a) {
      if (record) ++out_.compared;
      auto it = b.find(set);
      const std::size_t have = it == b.end() ? 0 : it->second.size();
      if (have < ids.size()) missing += ids.size() - have;
      for (std::size_t i = 0; i < std::min(have, ids.size()); ++i) mapping[ids[i]] = it->second[i];
    }
    for (const auto& [set, ids] : b) {
      auto it = a.find(set);
      const std::size_t have = it == a.end() ? 0 : it->second.size();
      if (have < ids.size()) extra += ids.size() - have;
    }
    if (record && (missing || extra)) {
      differ(key, std::to_string(missing) + " of the reference's not found in the other, " + std::to_string(extra) +
                      " of the other's not in the reference (" + how + ")");
    }
    return mapping;
  }

  const Json& ref_;
  const Json& other_;
  const CompareOptions& o_;
  ReportComparison& out_;
};

}  // namespace

namespace {

// Sheets by their component sets (in the reference's component numbering), then I2 / I3 of
// the matched sheets; returns reference sheet id -> other sheet id.
std::map<std::uint64_t, std::uint64_t> compare_sheets(Comparer& c, const Json* ref_sheets, const Json* other_sheets,
                                                      const std::map<std::uint64_t, std::uint64_t>& comp) {
  std::map<std::uint64_t, std::uint64_t> inverse;
  for (auto [r, o] : comp) inverse[o] = r;
  Json translated = Json::array();
  for (const Json& s : *other_sheets) {
    Json t = s;
    t["components"] = Json::array();
    for (const Json& x : s.value("components", Json::array())) {
      const auto it = inverse.find(x.get<std::uint64_t>());
      t["components"].push_back(it == inverse.end() ? 0xFFFFFFFFFFull : it->second);
    }
    translated.push_back(t);
  }
  auto sheets = c.match("sheets.list", "by component sets", Comparer::sets(ref_sheets, "components"),
                              Comparer::sets(&translated, "components"), c.wanted("sheets.list"));
  std::map<std::uint64_t, const Json*> by_id;
  for (const Json& s : *other_sheets) by_id[s.value("id", std::uint64_t{0})] = &s;
  for (const char* k : {"i2", "i3"}) {
    const std::string key = std::string("sheets.list.") + k;
    if (!c.wanted(key)) continue;
    for (const Json& s : *ref_sheets) {
      const auto it = sheets.find(s.at("id").get<std::uint64_t>());
      if (it == sheets.end() || !by_id.count(it->second)) continue;
      const Json& theirs = *by_id[it->second];
      if (!theirs.contains(k)) continue;
      ++c.out_.compared;
      if (s.value(k, 0) != theirs.value(k, 0)) {
        c.differ(key, "sheet " + s.at("id").dump() + " reference " + s.at(k).dump() + ", other " + theirs[k].dump(),
                 s.value(k, 0), theirs.value(k, 0));
      }
    }
  }
  return sheets;
}

// Matrix entries through the sheet matching (a pair the other does not list counts as 0).
void compare_matrix(Comparer& c, const Json* ref_rel, const Json* other_rel,
                    const std::map<std::uint64_t, std::uint64_t>& sheets, double tolerance) {
  std::map<std::pair<std::uint64_t, std::uint64_t>, double> theirs;
  for (const Json& r : *other_rel) {
    const auto a = r.at("a").get<std::uint64_t>(), b = r.at("b").get<std::uint64_t>();
    theirs[{std::min(a, b), std::max(a, b)}] = r.at("m").get<double>();
  }
  std::size_t wrong = 0;
  std::string first;
  for (const Json& r : *ref_rel) {
    const auto ia = sheets.find(r.at("a").get<std::uint64_t>()), ib = sheets.find(r.at("b").get<std::uint64_t>());
    if (ia == sheets.end() || ib == sheets.end()) continue;
    ++c.out_.compared;
    const auto key = std::pair{std::min(ia->second, ib->second), std::max(ia->second, ib->second)};
    const auto it = theirs.find(key);
    const double x = r.at("m").get<double>(), y = it == theirs.end() ? 0.0 : it->second;
    if (std::abs(x - y) > tolerance * std::max({1.0, std::abs(x), std::abs(y)})) {
      if (wrong++ == 0)
        first = "(" + r.at("a").dump() + ", " + r.at("b").dump() + "): reference " + std::to_string(x) + ", other " +
                std::to_string(y);
    }
  }
  if (wrong) c.differ("relations.list", "matrix: " + std::to_string(wrong) + " entries differ, first " + first);
}

// Per-sheet dual surfaces through the sheet matching: each field below compared on every
// matched sheet, one difference per field (how many sheets differ, the first).
void compare_dual_surfaces(Comparer& c, const Json& ref_list, const Json& other_list,
                           const std::map<std::uint64_t, std::uint64_t>& sheets) {
  std::map<std::uint64_t, const Json*> theirs;
  for (const Json& d : other_list) {
    if (d.contains("sheet")) theirs[d["sheet"].get<std::uint64_t>()] = &d;
  }
  for (const char* field : {"faces", "visits", "crossings", "vertices", "edges", "boundary_loops", "euler", "pieces",
                            "orientable", "non_manifold_edges"}) {
    const std::string key = std::string("dual_surfaces.list.") + field;
    if (!c.wanted(key)) continue;
    std::size_t wrong = 0;
    std::string first;
    for (const Json& d : ref_list) {
      const auto m = sheets.find(d.value("sheet", std::uint64_t{0}));
      if (m == sheets.end() || !d.contains(field)) continue;
      const auto it = theirs.find(m->second);
      if (it == theirs.end() || !it->second->contains(field)) continue;
      ++c.out_.compared;
      if (d[field] != (*it->second)[field] && wrong++ == 0)
        first = "sheet " + d.at("sheet").dump() + " reference " + d[field].dump() + ", other " + (*it->second)[field].dump();
    }
    if (wrong) c.differ(key, std::to_string(wrong) + " sheets differ, first " + first);
  }
}

// Totals over the constraints' per-sheet list (fine sheets, numbered by each tool its own way).
void compare_constraint_sheet_totals(Comparer& c, const Json& reference, const Json& other) {
  const Json* ref_list = at(reference, {"constraints", "sheets"});
  if (!ref_list || !ref_list->is_array()) return;
  const Json* other_list = at(other, {"constraints", "sheets"});
  for (const char* field : {"edges", "regular_edges", "hexes", "slots"}) {
    const std::string key = std::string("constraints.sheets.") + field;
    if (!c.wanted(key)) continue;
    auto total = [&](const Json* list) -> std::optional<std::uint64_t> {
      if (!list || !list->is_array()) return std::nullopt;
      std::uint64_t sum = 0;
      for (const Json& s : *list) {
        if (!s.contains(field)) return std::nullopt;
        sum += s[field].get<std::uint64_t>();
      }
      return sum;
    };
    const auto a = total(ref_list);
    const auto b = total(other_list);
    if (!a || !c.present_in_other(key, b ? other_list : nullptr, "a total of " + std::to_string(*a))) continue;
    ++c.out_.compared;
    if (*a != *b)
      c.differ(key, "total over sheets reference " + std::to_string(*a) + ", other " + std::to_string(*b),
               static_cast<double>(*a), static_cast<double>(*b));
  }
}

// The scalar counts both reports carry, compared one by one.
void compare_counts(Comparer& c) {
  for (auto path : {std::initializer_list<const char*>{"mesh", "vertices"},
                    {"mesh", "hexes"},
                    {"singularities", "edges"},
                    {"singularities", "vertices"},
                    {"singularities", "curve_count"},
                    {"base_complex", "corners"},
                    {"base_complex", "links"},
                    {"base_complex", "patches"},
                    {"base_complex", "components"},
                    {"dual", "sheets"},
                    {"dual", "chords"},
                    {"sheets", "count"},
                    {"main_sheets", "count"},
                    {"complexity", "all"},
                    {"complexity", "main"},
                    {"complexity", "effectiveness"},
                    {"valid"},
                    {"quality", "inverted"},
                    {"quality", "min_scaled_jacobian"},
                    {"dual_surfaces", "count"},
                    {"dual_surfaces", "chords"},
                    {"dual_surfaces", "closed"},
                    {"dual_surfaces", "self_intersecting"},
                    {"dual_surfaces", "non_orientable"},
                    {"constraints", "surfaces"},
                    {"constraints", "curves"},
                    {"constraints", "vertices"},
                    {"constraints", "boundary", "surfaces_satisfied"},
                    {"constraints", "boundary", "curves_satisfied"},
                    {"constraints", "boundary", "vertices_satisfied"},
                    {"constraints", "doublets", "hex_pairs"},
                    {"constraints", "doublets", "boundary_face_pairs"},
                    {"constraints", "near_doublets", "count"}}) {
    c.number(path);
  }
}

// Singular curves by their vertex sets.
void compare_curves(Comparer& c, const Json& reference, const Json& other) {
  if (const Json* curves = at(reference, {"singularities", "curves"}); curves && c.wanted("singularities.curves")) {
    const Json* theirs = at(other, {"singularities", "curves"});
    if (c.present_in_other("singularities.curves", theirs, "a list"))
      c.match("singularities.curves", "by vertex sets", Comparer::sets(curves, "vertices"),
              Comparer::sets(theirs, "vertices"));
  }
}

// Components by their hexes: compared when asked for, otherwise matched quietly when the sheets
// need the correspondence. Returns reference component -> other component.
std::map<std::uint64_t, std::uint64_t> match_components(Comparer& c, const Json& reference, const Json& other,
                                                        bool want_sheets) {
  const Json* ref_comps = at(reference, {"base_complex", "component_list"});
  const Json* other_comps = at(other, {"base_complex", "component_list"});
  const bool want_comps = ref_comps && c.wanted("base_complex.component_list");
  if (want_comps && c.present_in_other("base_complex.component_list", other_comps, "a list")) {
    return c.match("base_complex.component_list", "by hex sets", Comparer::sets(ref_comps, "hexes"),
                   Comparer::sets(other_comps, "hexes"));
  }
  if (want_sheets && ref_comps && other_comps) {
    return c.match("base_complex.component_list", "", Comparer::sets(ref_comps, "hexes"),
                   Comparer::sets(other_comps, "hexes"), false);  // only for the sheets' correspondence
  }
  return {};
}

// The components, then the sheets matched through them, and the relations and dual surfaces
// matched through the sheets.
void compare_sheet_lists(Comparer& c, const Json& reference, const Json& other, double tolerance,
                         ReportComparison& out) {
  const Json* ref_sheets = at(reference, {"sheets", "list"});
  const Json* ref_duals = at(reference, {"dual_surfaces", "list"});
  const bool want_duals = ref_duals && c.wanted("dual_surfaces.list");
  const bool want_sheets = ref_sheets && (c.wanted("sheets.list") || c.wanted("relations.list") || want_duals);
  const std::map<std::uint64_t, std::uint64_t> comp = match_components(c, reference, other, want_sheets);
  if (!want_sheets) return;
  const Json* other_comps = at(other, {"base_complex", "component_list"});
  const Json* other_sheets = at(other, {"sheets", "list"});
  // Sheets are matched through the components: without the other's component list they cannot be.
  const Json* usable = other_comps ? other_sheets : nullptr;
  if (c.present_in_other("sheets.list", usable, "a list")) {
    const auto sheets = compare_sheets(c, ref_sheets, other_sheets, comp);
    const Json* ref_rel = at(reference, {"relations", "list"});
    const Json* other_rel = at(other, {"relations", "list"});
    if (ref_rel && c.wanted("relations.list") && c.present_in_other("relations.list", other_rel, "a list"))
      compare_matrix(c, ref_rel, other_rel, sheets, tolerance);
    const Json* other_duals = at(other, {"dual_surfaces", "list"});
    if (want_duals && c.present_in_other("dual_surfaces.list", other_duals, "a list"))
      compare_dual_surfaces(c, *ref_duals, *other_duals, sheets);
  } else if (want_duals) {
    out.not_compared.push_back("dual_surfaces.list");  // matched through the sheets, which are not
  }
}

}  // namespace

bool key_selected(const std::string& key, const std::string& selector) {
  return key == selector || (key.size() > selector.size() && key.compare(0, selector.size(), selector) == 0 &&
                             key[selector.size()] == '.');
}

ReportComparison compare_reports(const Json& reference, const Json& other, double tolerance) {
  CompareOptions o;
  o.tolerance = tolerance;
  return compare_reports(reference, other, o);
}

ReportComparison compare_reports(const Json& reference, const Json& other, const CompareOptions& options) {
  ReportComparison out;
  Comparer c(reference, other, options, out);
  try {
    compare_counts(c);
    compare_curves(c, reference, other);
    compare_constraint_sheet_totals(c, reference, other);
    compare_sheet_lists(c, reference, other, options.tolerance, out);
  } catch (const nlohmann::json::exception& e) {  // a list entry that is not what the schema says
    throw InputError(std::string("a report does not follow the schema: ") + e.what());
  }
  if (out.compared == 0 && out.items.empty())
    c.differ("report", "nothing to compare: the other report has none of the reference's keys");
  for (const ReportDifference& d : out.items) out.differences.push_back(d.line());
  return out;
}

}  // namespace hexproof
