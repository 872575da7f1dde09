#include "reference/report/compare_reports.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "generators/polycube.h"
#include "properties/reference_report.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"
#include "support/analysis.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

nlohmann::json report_of(const HexMesh& m) {
  const testing::Analysis a = testing::analyse(m);
  const SheetDecomposition d(a.bc, MetricProfile::kPaper);
  nlohmann::json doc;
  doc["mesh"] = {{"vertices", m.vertex_count()}, {"hexes", m.hex_count()}};
  doc["singularities"] = singularities_json(a.topo, a.sing);
  doc["base_complex"] = base_complex_json(a.topo, a.bc);
  add_sheet_sections(doc, d);
  return doc;
}

// Renumbers components (reversed) and sheets (reversed) consistently, as another
// implementation with other ids would.
nlohmann::json renumbered(nlohmann::json doc) {
  const std::uint64_t nc = doc["base_complex"]["components"], ns = doc["sheets"]["count"];
  for (auto& c : doc["base_complex"]["component_list"]) c["id"] = nc - 1 - c["id"].get<std::uint64_t>();
  std::reverse(doc["base_complex"]["component_list"].begin(), doc["base_complex"]["component_list"].end());
  for (auto& s : doc["sheets"]["list"]) {
    s["id"] = ns - 1 - s["id"].get<std::uint64_t>();
    for (auto& c : s["components"]) c = nc - 1 - c.get<std::uint64_t>();
  }
  for (auto& r : doc["relations"]["list"]) {
    r["a"] = ns - 1 - r["a"].get<std::uint64_t>();
    r["b"] = ns - 1 - r["b"].get<std::uint64_t>();
  }
  std::reverse(doc["singularities"]["curves"].begin(), doc["singularities"]["curves"].end());
  if (doc.contains("dual_surfaces")) {
    for (auto& d : doc["dual_surfaces"]["list"]) d["sheet"] = ns - 1 - d["sheet"].get<std::uint64_t>();
  }
  return doc;
}

const HexMesh kPlus = make_polycube({{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 0}, {1, 1, 1}}, 1);

TEST(CompareReports, AgreesUpToRenumbering) {
  const nlohmann::json ref = report_of(kPlus);
  const ReportComparison same = compare_reports(ref, ref);
  EXPECT_TRUE(same.agree());
  const ReportComparison c = compare_reports(ref, renumbered(ref));
  EXPECT_TRUE(c.agree()) << (c.differences.empty() ? "" : c.differences[0]);
  EXPECT_GT(c.compared, 20u);
}

TEST(CompareReports, FindsAMovedHexACountAndAMatrixEntry) {
  const nlohmann::json ref = report_of(kPlus);
  nlohmann::json other = renumbered(ref);
  // Move one hex from the first component to the second.
  auto& list = other["base_complex"]["component_list"];
  const auto h = list[0]["hexes"][0];
  list[0]["hexes"].erase(0);
  list[1]["hexes"].push_back(h);
  other["sheets"]["count"] = ref["sheets"]["count"].get<int>() + 1;
  other["relations"]["list"][0]["m"] = other["relations"]["list"][0]["m"].get<double>() + 0.5;
  const ReportComparison c = compare_reports(ref, other);
  ASSERT_FALSE(c.agree());
  auto mentions = [&](const std::string& what) {
    return std::any_of(c.differences.begin(), c.differences.end(),
                       [&](const std::string& d) { return d.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(mentions("base_complex.component_list:"));
  EXPECT_TRUE(mentions("sheets.count"));
}

TEST(CompareReports, MatrixEntryDifferenceIsFound) {
  const nlohmann::json ref = report_of(kPlus);
  nlohmann::json other = renumbered(ref);
  ASSERT_FALSE(other["relations"]["list"].empty());
  other["relations"]["list"][0]["m"] = other["relations"]["list"][0]["m"].get<double>() + 0.5;
  const ReportComparison c = compare_reports(ref, other);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_NE(c.differences[0].find("matrix"), std::string::npos) << c.differences[0];
  EXPECT_TRUE(compare_reports(ref, other, 0.9).agree());  // within a loose tolerance
}

// An adapter that writes counts only: what it lacks is not compared, and listed.
TEST(CompareReports, ComparesOnlyTheKeysTheOtherHas) {
  const nlohmann::json ref = report_of(kPlus);
  nlohmann::json counts = {{"singularities", {{"curve_count", ref["singularities"]["curve_count"]}}},
                           {"sheets", {{"count", ref["sheets"]["count"]}}}};
  ReportComparison c = compare_reports(ref, counts);
  EXPECT_TRUE(c.agree()) << c.differences[0];
  EXPECT_EQ(c.compared, 2u);
  auto lacks = [&](const std::string& k) {
    return std::find(c.not_compared.begin(), c.not_compared.end(), k) != c.not_compared.end();
  };
  EXPECT_TRUE(lacks("singularities.curves"));
  EXPECT_TRUE(lacks("base_complex.components"));
  EXPECT_TRUE(lacks("sheets.list"));
  EXPECT_FALSE(lacks("sheets.count"));
  // A count that differs still disagrees, and --ignore hides it.
  counts["sheets"]["count"] = ref["sheets"]["count"].get<int>() + 1;
  EXPECT_FALSE(compare_reports(ref, counts).agree());
  CompareOptions o;
  o.ignore = {"sheets"};
  c = compare_reports(ref, counts, o);
  EXPECT_TRUE(c.agree());
  EXPECT_EQ(c.compared, 1u);
  // --keys names what must be there: a key the other lacks is then a difference.
  o = {};
  o.keys = {"singularities.curve_count", "base_complex.components"};
  c = compare_reports(ref, counts, o);
  ASSERT_EQ(c.items.size(), 1u);
  EXPECT_EQ(c.items[0].key, "base_complex.components");
  // Nothing in common is not an agreement.
  EXPECT_FALSE(compare_reports(ref, nlohmann::json::object()).agree());
}

TEST(CompareReports, KeySelection) {
  EXPECT_TRUE(key_selected("complexity.main", "complexity"));
  EXPECT_TRUE(key_selected("complexity", "complexity"));
  EXPECT_FALSE(key_selected("complexity_x", "complexity"));
  EXPECT_FALSE(key_selected("complexity", "complexity.main"));
}

// The full report (dual surfaces and constraints included): per-sheet dual-surface fields are
// compared through the sheet matching, the constraints' per-sheet counts as totals, and a
// report without them names them as not compared.
TEST(CompareReports, DualSurfacesAndConstraintTotals) {
  const nlohmann::json ref = properties::reference_report(kPlus);
  ASSERT_TRUE(ref.contains("dual_surfaces") && ref.contains("constraints"));
  const ReportComparison same = compare_reports(ref, renumbered(ref));
  EXPECT_TRUE(same.agree()) << (same.differences.empty() ? "" : same.differences[0]);
  nlohmann::json other = renumbered(ref);
  auto& first = other["dual_surfaces"]["list"][0];
  first["faces"] = first["faces"].get<int>() + 1;
  auto& fine = other["constraints"]["sheets"][0];
  fine["regular_edges"] = fine["regular_edges"].get<int>() - 1;
  const ReportComparison c = compare_reports(ref, other);
  std::vector<std::string> keys;
  for (const ReportDifference& d : c.items) keys.push_back(d.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"constraints.sheets.regular_edges", "dual_surfaces.list.faces"}));
  nlohmann::json counts_only = ref;
  counts_only.erase("dual_surfaces");
  counts_only.erase("constraints");
  const ReportComparison n = compare_reports(ref, counts_only);
  EXPECT_TRUE(n.agree());
  for (const char* k : {"dual_surfaces.count", "dual_surfaces.list", "constraints.curves", "constraints.sheets.edges"})
    EXPECT_NE(std::find(n.not_compared.begin(), n.not_compared.end(), k), n.not_compared.end()) << k;
}

}  // namespace
}  // namespace hexproof
