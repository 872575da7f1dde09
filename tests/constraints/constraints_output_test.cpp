// The outputs of the constraint report: the JSON section, the report.md section, features.vtu.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "generators/grid.h"
#include "generators/pillow.h"
#include "reference/constraints/constraints.h"
#include "reference/export/constraints_md.h"
#include "reference/export/features_vtu.h"
#include "reference/mesh/errors.h"
#include "reference/report/constraints_report.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

// The whitespace-separated values of the DataArray called `name`.
std::vector<long long> data_array(const std::string& vtu, const std::string& name) {
  const std::size_t at = vtu.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t begin = vtu.find('>', at) + 1, end = vtu.find("</DataArray>", begin);
  std::istringstream in(vtu.substr(begin, end - begin));
  std::vector<long long> out;
  long long v;
  while (in >> v) out.push_back(v);
  return out;
}

TEST(ConstraintsOutput, JsonHasFixedKeysAndIsDeterministic) {
  const HexMesh m = make_grid(2, 3, 4);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  const ConstraintReport r = measure_constraints(m, t, d);
  const nlohmann::json j = constraints_to_json(t, r);
  for (const char* key : {"surfaces", "curves", "vertices", "surfaces_multi_sheet", "sheets", "boundary",
                          "surface_list", "curve_list", "vertex_list", "worst_sheets", "doublets", "near_doublets"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["surfaces"], 6);
  EXPECT_EQ(j["curves"], 12);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["sheets"].size(), 9u);
  EXPECT_EQ(j["surface_list"].size(), 6u);
  EXPECT_EQ(j["vertex_list"][0]["vertex"], 0);  // the grid's corner (0,0,0)
  EXPECT_EQ(j["feature_source"], "dihedral");
  EXPECT_FALSE(j.contains("tags"));
  // A second run over a second topology of the same mesh gives the same bytes.
  const Topology t2 = Topology::build(m);
  const FineDual d2 = FineDual::build(t2);
  EXPECT_EQ(constraints_to_json(t2, measure_constraints(m, t2, d2)).dump(), j.dump());
  const nlohmann::json counts = constraints_to_json(t, r, /*lists=*/false);
  EXPECT_TRUE(counts["surface_list"].empty());
  EXPECT_EQ(counts["sheets"].size(), 9u);
}

// The per-sheet list, streamed by its writer (the CLI's path), is the bytes of the DOM built at
// once, also for a measure without values (count 0: min, mean and max null) and fractions.
TEST(ConstraintsOutput, StreamedSheetListIsTheDomsBytes) {
  const HexMesh m = make_grid(2, 3, 4);
  const Topology t = Topology::build(m);
  ConstraintReport r = measure_constraints(m, t, FineDual::build(t));
  ASSERT_GE(r.sheets.size(), 2u);
  r.sheets[0].curvature = Stats{};
  r.sheets[1].keystone = Stats{3, 0.125, 1.0 / 3.0, 2.5};
  r.sheets[1].regular_edges = r.sheets[1].edges / 3;
  const nlohmann::json dom = constraints_to_json(t, r);
  const nlohmann::json none = nullptr;
  EXPECT_EQ(dom["sheets"][0]["curvature_deg"], (nlohmann::json{{"count", 0}, {"max", none}, {"mean", none}, {"min", none}}));
  EXPECT_EQ(dom["sheets"][1]["keystone"]["mean"], 1.0 / 3.0);
  DeferredJson deferred;
  const nlohmann::json placeholders = constraints_to_json(t, r, /*lists=*/true, &deferred);
  EXPECT_FALSE(deferred.empty());
  for (const std::size_t indent_limit : {std::size_t{0}, std::size_t{1} << 30}) {
    std::ostringstream streamed;
    write_json_stream(placeholders, deferred, streamed, indent_limit);
    EXPECT_EQ(streamed.str(), (indent_limit == 0 ? dom.dump() : dom.dump(2)) + "\n");
  }
}

// The report's edge flags and near-doublet ids are those of the topology it was measured on:
// written against another one, it is refused instead of read out of range.
TEST(ConstraintsOutput, ReportOfAnotherTopologyIsRefused) {
  const HexMesh small = make_grid(1, 1, 1), large = make_grid(2, 2, 2);
  const Topology ts = Topology::build(small), tl = Topology::build(large);
  const ConstraintReport r = measure_constraints(small, ts, FineDual::build(ts));
  EXPECT_NO_THROW((void)constraints_to_json(ts, r));
  EXPECT_THROW((void)constraints_to_json(tl, r), UsageError);
}

TEST(ConstraintsOutput, MultiSheetSurfaceListsItsTransitionHexes) {
  const HexMesh grid = make_grid(3, 3, 2);
  std::vector<std::uint8_t> shrink(grid.hex_count(), 0);
  shrink[1 + 3 * (1 + 3 * 1)] = 1;  // the middle hex of the top layer
  const HexMesh m = pillow(grid, shrink);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  const nlohmann::json j = constraints_to_json(t, measure_constraints(m, t, d));
  ASSERT_EQ(j["surfaces_multi_sheet"].size(), 1u);
  const auto& s = j["surfaces_multi_sheet"][0];
  EXPECT_EQ(s["sheets"].size(), 2u);
  // The pillow hex under the top quad and the four top-layer hexes around it.
  EXPECT_EQ(s["transition_hex_count"], 5);
  EXPECT_EQ(s["transition_hexes"].size(), 5u);
  EXPECT_EQ(j["boundary"]["satisfied"], false);
}

TEST(ConstraintsOutput, MarkdownSectionCountsTheConstraints) {
  const HexMesh m = make_grid(2, 2, 2);
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  const std::string md = constraints_markdown(measure_constraints(m, t, d));
  EXPECT_EQ(md.rfind("## Constraints ([SJ08])\n", 0), 0u) << md;
  EXPECT_NE(md.find("| 1. each surface captured by one sheet | 6 / 6 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2. each curve followed by consecutive chords | 12 / 12 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3. each vertex with enough centroids | 8 / 8 |"), std::string::npos) << md;
  // One row per sheet in the quality table: six sheets, each 90 degrees everywhere.
  std::size_t rows = 0;
  for (std::size_t at = md.find("| 90 / 90 / 90 |"); at != std::string::npos;
       at = md.find("| 90 / 90 / 90 |", at + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 6u);
}

TEST(ConstraintsOutput, FeaturesVtuHoldsQuadsCurvesAndVertices) {
  const HexMesh m = testing::single_hex();
  const Topology t = Topology::build(m);
  const FineDual d = FineDual::build(t);
  const ConstraintReport r = measure_constraints(m, t, d);
  const std::string vtu = features_vtu(m, t, d, r.features);
  EXPECT_NE(vtu.find("NumberOfPoints=\"8\" NumberOfCells=\"26\""), std::string::npos);
  const auto types = data_array(vtu, "types");
  ASSERT_EQ(types.size(), 26u);
  EXPECT_EQ(std::count(types.begin(), types.end(), 9), 6);   // quads
  EXPECT_EQ(std::count(types.begin(), types.end(), 4), 12);  // one polyline per box edge
  EXPECT_EQ(std::count(types.begin(), types.end(), 1), 8);   // corners
  const auto surface = data_array(vtu, "surface");
  const auto curve = data_array(vtu, "curve");
  ASSERT_EQ(surface.size(), 26u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(surface[i], i);  // each face its own surface, in face order
  for (int i = 6; i < 26; ++i) EXPECT_EQ(surface[i], -1);
  for (int i = 6; i < 18; ++i) EXPECT_EQ(curve[i], i - 6);
  // offsets end at 6*4 + 12*2 + 8 connectivity entries
  EXPECT_EQ(data_array(vtu, "offsets").back(), 6 * 4 + 12 * 2 + 8);
  EXPECT_EQ(data_array(vtu, "connectivity").size(), 56u);
}

}  // namespace
}  // namespace hexproof
