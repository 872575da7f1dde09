#include "reference/analysis/analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "generators/grid.h"
#include "generators/polycube.h"
#include "generators/revolve.h"
#include "reference/report/analysis_report.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

// The L of three voxels (sheet_decomposition_test.cpp works it by hand): five sheets, and dual
// surfaces with chords.
HexMesh l_shape() { return make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2); }

// What the stages computed, read through every accessor, to compare before and after a move.
struct Snapshot {
  std::size_t hexes = 0, components = 0, sheets = 0, relations = 0, duals = 0;
  std::vector<double> matrix_values;
  std::vector<std::uint32_t> main;
  std::size_t chords = 0;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const Analysis& a) {
  Snapshot s;
  s.hexes = a.mesh().hex_count();
  s.components = a.base_complex().component_count();
  const SheetDecomposition& d = a.sheets();
  s.sheets = d.sheets().sheet_count();
  s.relations = d.relations().list().size();
  for (std::uint32_t r = 0; r < s.relations; ++r) s.matrix_values.push_back(d.matrix().value(r));
  s.main = raw_ids(d.main().main);
  s.duals = a.dual_surfaces().size();
  for (const auto& dual : a.dual_surfaces()) s.chords += dual->chords().sheets().sheet_count();
  return s;
}

TEST(Analysis, MovedAnalysisKeepsEveryStage) {
  Analysis first = analyze(l_shape());
  const Snapshot before = snapshot(first);
  ASSERT_EQ(before.sheets, 5u);
  ASSERT_FALSE(before.main.empty());
  ASSERT_GT(before.chords, 0u);
  const Topology* topo = &first.topology();

  Analysis second(std::move(first));
  EXPECT_EQ(snapshot(second), before);
  EXPECT_EQ(&second.topology(), topo);  // the stages did not move, so views into them still hold
  EXPECT_EQ(second.topology().hex_count(), second.mesh().hex_count());

  // Move-assignment over an analysis of another mesh: the old stages go, the moved ones stay.
  Analysis third = analyze(make_polycube({{0, 0, 0}}, 1));
  ASSERT_NE(snapshot(third), before);
  third = std::move(second);
  EXPECT_EQ(snapshot(third), before);
  // A fresh analysis of the same mesh agrees with the twice-moved one.
  EXPECT_EQ(snapshot(analyze(l_shape())), before);
}

// The decomposition owns its matrix's relations: a copy stays whole after the original dies.
// Without the vertex-to-hex map after validation and without the fine dual's hex lists (what
// `hexproof analyze --json --no-lists` asks for), the report without lists is the same bytes.
TEST(Analysis, LeanOptionsGiveTheSameReportWithoutLists) {
  const std::vector<HexMesh> meshes = {l_shape(), make_grid(3, 2, 4), revolve_square(1, 8, 1),
                                       make_polycube({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}}, 2)};
  AnalysisOptions lean;
  lean.keep_vertex_hexes = false;
  lean.keep_dual_hex_lists = false;
  for (const HexMesh& m : meshes) {
    const Analysis full = analyze(m);
    const Analysis small = analyze(m, lean);
    ASSERT_TRUE(small.analysed());
    EXPECT_EQ(analysis_json(small, false).dump(), analysis_json(full, false).dump());
    EXPECT_TRUE(full.topology().has_vertex_hexes());
    EXPECT_FALSE(small.topology().has_vertex_hexes());
    EXPECT_TRUE(full.fine_dual().has_hex_lists());
    EXPECT_FALSE(small.fine_dual().has_hex_lists());
    EXPECT_THROW((void)small.fine_dual().sheet_hexes(0), std::logic_error);
    EXPECT_THROW((void)small.fine_dual().chord_hexes(0), std::logic_error);
    EXPECT_EQ(small.validation().valid(), full.validation().valid());
  }
}

// The work beside the constraints stage gets the analysis's own dual surfaces once, after their
// stage and before the constraints'; its wait is the caller's when nothing throws. A run that
// stops before the constraints starts none.
TEST(Analysis, WorkBesideTheConstraintsGetsTheDualSurfaces) {
  std::vector<std::string> events;
  const std::vector<std::unique_ptr<DualSurfaceAnalysis>>* seen = nullptr;
  AnalysisOptions options;
  options.progress = [&](std::string_view stage, bool done) {
    if (!done) events.emplace_back(stage);
  };
  options.beside_constraints = [&](const Topology&, const BaseComplex&,
                                   const std::vector<std::unique_ptr<DualSurfaceAnalysis>>& duals) {
    events.emplace_back("beside");
    seen = &duals;
    return std::function<void()>([&] { events.emplace_back("waited"); });
  };
  {
    Analysis a = analyze(l_shape(), options);
    EXPECT_EQ(seen, &a.dual_surfaces());
    ASSERT_GE(events.size(), 3u);
    EXPECT_EQ(events[events.size() - 3], "dual surfaces, 2D base complexes, chords, main chords");
    EXPECT_EQ(events[events.size() - 2], "beside");
    EXPECT_EQ(events.back(), "constraints");
    // The caller reads the stages while the work may still run: no wait yet.
    EXPECT_EQ(std::count(events.begin(), events.end(), "waited"), 0);
    const Analysis moved = std::move(a);  // moving waits for nothing
    EXPECT_EQ(std::count(events.begin(), events.end(), "waited"), 0);
  }
  // The analysis going waits for the work beside its constraints stage, once.
  EXPECT_EQ(events.back(), "waited");
  EXPECT_EQ(std::count(events.begin(), events.end(), "waited"), 1);
  // The constraints stage throws (here its progress call): the work is waited for before the
  // dual surfaces go.
  events.clear();
  AnalysisOptions throwing = options;
  throwing.progress = [&](std::string_view stage, bool done) {
    if (stage == "constraints" && !done) throw std::runtime_error("stop");
  };
  EXPECT_THROW((void)analyze(l_shape(), throwing), std::runtime_error);
  EXPECT_EQ(events, (std::vector<std::string>{"beside", "waited"}));
  events.clear();
  options.last_stage = AnalysisStage::kDualSurfaces;
  (void)analyze(l_shape(), options);
  EXPECT_EQ(std::count(events.begin(), events.end(), "beside"), 0);
}

TEST(Analysis, CopiedSheetDecompositionOutlivesItsSource) {
  AnalysisOptions options;
  options.last_stage = AnalysisStage::kSheets;
  const Analysis a = analyze(l_shape(), options);
  std::vector<SheetDecomposition> copies;
  {
    const SheetDecomposition original(a.base_complex(), MetricProfile::kPaper);
    copies.push_back(original);
  }
  copies.reserve(8);  // moves the copy to new storage as well
  const SheetDecomposition& d = copies.front();
  const SheetDecomposition& ref = a.sheets();
  ASSERT_EQ(d.relations().list().size(), ref.relations().list().size());
  EXPECT_EQ(&d.matrix().relations(), &d.relations());
  for (std::uint32_t r = 0; r < d.relations().list().size(); ++r) {
    EXPECT_EQ(d.matrix().value(r), ref.matrix().value(r));
    EXPECT_EQ(d.matrix().entry(d.relations().list()[r].a, d.relations().list()[r].b), ref.matrix().value(r));
  }
  EXPECT_EQ(d.main().main, ref.main().main);
}

}  // namespace
}  // namespace hexproof
