#include "reference/report/compare_reports.h"

// GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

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
  Comparer(const Json& ref, const Json& other, double tol, ReportComparison& out)
      : ref_(ref), other_(other), tol_(tol), out_(out) {}

  void number(std::initializer_list<const char*> path) {
    const Json* a = at(ref_, path);
    const Json* b = at(other_, path);
    if (!a) return;  // not in the reference: nothing to compare
    ++out_.compared;
    if (!b) {
      out_.differences.push_back(path_name(path) + ": missing (reference has " + a->dump() + ")");
      return;
    }
    if (a->is_number_integer() && b->is_number_integer()) {
      if (*a != *b) out_.differences.push_back(path_name(path) + ": reference " + a->dump() + ", other " + b->dump());
    } else if (a->is_number() && b->is_number()) {
      const double x = a->get<double>(), y = b->get<double>();
      if (std::abs(x - y) > tol_ * std::max({1.0, std::abs(x), std::abs(y)})) {
        out_.differences.push_back(path_name(path) + ": reference " + a->dump() + ", other " + b->dump());
      }
    } else if (*a != *b) {
      out_.differences.push_back(path_name(path) + ": reference " + a->dump() + ", other " + b->dump());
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
          const auto a = x[0].get<std::uint64_t>(), b = x[1].get<std::uint64_t>();
          s.push_back(std::min(a, b) * 0x100000000ull + std::max(a, b));
        } else {
          s.push_back(x.get<std::uint64_t>());
        }
      }
      std::sort(s.begin(), s.end());
      out[s].push_back(item.contains(id) ? item[id].get<std::uint64_t>() : out.size());
    }
    return out;
  }

  // Matches two families of entities by their sets; returns reference id -> other id.
  std::map<std::uint64_t, std::uint64_t> match(const char* what, const std::map<IdSet, std::vector<std::uint64_t>>& a,
                                               const std::map<IdSet, std::vector<std::uint64_t>>& b) {
    std::map<std::uint64_t, std::uint64_t> mapping;
    std::size_t missing = 0, extra = 0;
    for (const auto& [set, ids] : a) {
      ++out_.compared;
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
    if (missing || extra) {
      out_.differences.push_back(std::string(what) + ": " + std::to_string(missing) +
                                 " of the reference's not found in the other, " + std::to_string(extra) +
                                 " of the other's not in the reference");
    }
    return mapping;
  }

  const Json& ref_;
  const Json& other_;
  double tol_;
  ReportComparison& out_;
};

}  // namespace

ReportComparison compare_reports(const Json& reference, const Json& other, double tolerance) {
  ReportComparison out;
  Comparer c(reference, other, tolerance, out);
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
                    {"quality", "min_scaled_jacobian"}}) {
    c.number(path);
  }
  // Singular curves by their edges, components by their hexes.
  if (at(reference, {"singularities", "curves"})) {
    c.match("singular curves (by vertex sets)", Comparer::sets(at(reference, {"singularities", "curves"}), "vertices"),
            Comparer::sets(at(other, {"singularities", "curves"}), "vertices"));
  }
  std::map<std::uint64_t, std::uint64_t> comp;
  if (at(reference, {"base_complex", "component_list"})) {
    comp =
        c.match("components (by hex sets)", Comparer::sets(at(reference, {"base_complex", "component_list"}), "hexes"),
                Comparer::sets(at(other, {"base_complex", "component_list"}), "hexes"));
  }
  // Sheets by their component sets, in the reference's component numbering.
  const Json* ref_sheets = at(reference, {"sheets", "list"});
  const Json* other_sheets = at(other, {"sheets", "list"});
  if (ref_sheets && !comp.empty()) {
    std::map<std::uint64_t, std::uint64_t> inverse;
    for (auto [r, o] : comp) inverse[o] = r;
    Json translated = Json::array();
    if (other_sheets) {
      for (const Json& s : *other_sheets) {
        Json t = s;
        t["components"] = Json::array();
        for (const Json& x : s["components"]) {
          const auto it = inverse.find(x.get<std::uint64_t>());
          t["components"].push_back(it == inverse.end() ? 0xFFFFFFFFFFull : it->second);
        }
        translated.push_back(t);
      }
    }
    const auto sheets = c.match("sheets (by component sets)", Comparer::sets(ref_sheets, "components"),
                                Comparer::sets(&translated, "components"));
    // I2 / I3 of matched sheets.
    std::map<std::uint64_t, const Json*> by_id;
    if (other_sheets) {
      for (const Json& s : *other_sheets) by_id[s["id"].get<std::uint64_t>()] = &s;
    }
    for (const Json& s : *ref_sheets) {
      const auto it = sheets.find(s["id"].get<std::uint64_t>());
      if (it == sheets.end() || !by_id.count(it->second)) continue;
      for (const char* k : {"i2", "i3"}) {
        ++out.compared;
        if (s.value(k, 0) != by_id[it->second]->value(k, 0)) {
          out.differences.push_back("sheet " + s["id"].dump() + ": " + k + " reference " + s[k].dump() + ", other " +
                                    (*by_id[it->second])[k].dump());
        }
      }
    }
    // Matrix entries through the sheet matching.
    const Json* ref_rel = at(reference, {"relations", "list"});
    const Json* other_rel = at(other, {"relations", "list"});
    if (ref_rel && other_rel) {
      std::map<std::pair<std::uint64_t, std::uint64_t>, double> theirs;
      for (const Json& r : *other_rel) {
        const auto a = r["a"].get<std::uint64_t>(), b = r["b"].get<std::uint64_t>();
        theirs[{std::min(a, b), std::max(a, b)}] = r["m"].get<double>();
      }
      std::size_t wrong = 0;
      std::string first;
      for (const Json& r : *ref_rel) {
        const auto ia = sheets.find(r["a"].get<std::uint64_t>()), ib = sheets.find(r["b"].get<std::uint64_t>());
        if (ia == sheets.end() || ib == sheets.end()) continue;
        ++out.compared;
        const auto key = std::pair{std::min(ia->second, ib->second), std::max(ia->second, ib->second)};
        const auto it = theirs.find(key);
        const double x = r["m"].get<double>(), y = it == theirs.end() ? 0.0 : it->second;
        if (std::abs(x - y) > tolerance * std::max({1.0, std::abs(x), std::abs(y)})) {
          if (wrong++ == 0)
            first = "(" + r["a"].dump() + ", " + r["b"].dump() + "): reference " + std::to_string(x) + ", other " +
                    std::to_string(y);
        }
      }
      if (wrong) out.differences.push_back("matrix: " + std::to_string(wrong) + " entries differ, first " + first);
    }
  }
  return out;
}

}  // namespace hexproof
