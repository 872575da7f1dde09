// The property catalogue (properties/catalogue.h) on random meshes from every generator, with
// RapidCheck (fixed seed and case count in CI through RC_PARAMS, scripts/test.sh), and on every
// mesh of the shipped corpus (and of the shared corpus when present).
#include "properties/catalogue.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <filesystem>
#include <set>

#include "properties/mesh_gen.h"
#include "properties/operation_laws.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "tests/support/test_meshes.h"

namespace hexproof {
namespace {

using properties::BaseKind;
using properties::PropertyResult;

void all_hold(const std::vector<PropertyResult>& results) {
  for (const PropertyResult& r : results) {
    if (!r.violation.empty()) RC_FAIL(r.group + " / " + r.name + ": " + r.violation);
  }
}

void mesh_properties_hold(const properties::MeshRecipe& recipe) {
  const auto a = properties::analyse_mesh(properties::build_mesh(recipe));
  all_hold(properties::check_mesh_properties(*a));
}

RC_GTEST_PROP(MeshProperties, HoldOnRandomGrids, ()) {
  mesh_properties_hold(*properties::mesh_recipes_of(BaseKind::kGrid));
}
RC_GTEST_PROP(MeshProperties, HoldOnRandomPolycubes, ()) {
  mesh_properties_hold(*properties::mesh_recipes_of(BaseKind::kPolycube));
}
RC_GTEST_PROP(MeshProperties, HoldOnRandomTetSplits, ()) {
  mesh_properties_hold(*properties::mesh_recipes_of(BaseKind::kTetsplit));
}
RC_GTEST_PROP(MeshProperties, HoldOnRandomRevolvedSquares, ()) {
  mesh_properties_hold(*properties::mesh_recipes_of(BaseKind::kRevolve));
}
RC_GTEST_PROP(MeshProperties, HoldOnRandomExtrudedFans, ()) {
  mesh_properties_hold(*properties::mesh_recipes_of(BaseKind::kFan));
}
RC_GTEST_PROP(MeshProperties, HoldOnRandomOctreeBlocks, ()) {
  mesh_properties_hold(*properties::mesh_recipes_of(BaseKind::kOctree));
}
// The same under the xu2018-code profile (the metric group changes its bounds).
RC_GTEST_PROP(MeshProperties, HoldOnRandomMeshesInTheXu2018Profile, ()) {
  const auto recipe = *properties::mesh_recipes();
  const auto a = properties::analyse_mesh(properties::build_mesh(recipe), MetricProfile::kXu2018Code);
  all_hold(properties::check_mesh_properties(*a));
}

// The laws that do not dice every sheet, on meshes from every generator.
RC_GTEST_PROP(OperationLaws, HoldOnRandomMeshes, ()) {
  const auto recipe = *properties::mesh_recipes();
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  all_hold(properties::check_operation_laws(properties::build_mesh(recipe), seed, false));
}
// All laws, dicing every sheet too, on meshes drawn at half size with at most one operation
// (dicing multiplies the hex count by 8 or 27).
RC_GTEST_PROP(OperationLaws, HoldWithFullDiceOnSmallMeshes, ()) {
  properties::RecipeLimits limits;
  limits.scale = 0.5;
  limits.max_ops = 1;
  const auto recipe = *properties::mesh_recipes(limits);
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  all_hold(properties::check_operation_laws(properties::build_mesh(recipe), seed, true));
}

TEST(Catalogue, HasAtLeastThirtyDistinctNamedProperties) {
  const auto names = properties::catalogue_names();
  const std::set<std::string> distinct(names.begin(), names.end());
  EXPECT_EQ(distinct.size(), names.size());
  EXPECT_GE(names.size(), 30u);
}

TEST(Catalogue, FingerprintsTellDifferentStructuresApart) {
  properties::MeshRecipe one, fan;
  fan.base = BaseKind::kFan;
  fan.size[0] = 5;
  const auto a = properties::structure_fingerprint(properties::build_mesh(one));
  const auto b = properties::structure_fingerprint(properties::build_mesh(fan));
  EXPECT_EQ(properties::compare_fingerprints(a, a, properties::FingerprintScope::kEverything), "");
  EXPECT_NE(properties::compare_fingerprints(a, b, properties::FingerprintScope::kEverything), "");
  EXPECT_NE(properties::compare_fingerprints(a, b, properties::FingerprintScope::kBaseComplex), "");
}

TEST(Catalogue, LawsRefuseMalformedInput) {
  const HexMesh grid = properties::build_mesh(properties::MeshRecipe{});
  EXPECT_THROW(properties::pillow_adds_sheets_and_hexes(grid, {1, 1}), std::invalid_argument);
  EXPECT_EQ(properties::dice_one_sheet_scales_its_hexes(grid, 99, 2), "no sheet 99");
}

std::vector<std::filesystem::path> meshes_in(const std::filesystem::path& dir) { return testing::corpus_meshes(dir); }

// Runs the single-mesh properties (and, for meshes of at most `law_hexes` hexes, the
// operation laws; those of at most `dice_hexes` also diced whole) on every analysable mesh.
std::size_t check_corpus(const std::filesystem::path& root, std::size_t law_hexes, std::size_t dice_hexes) {
  std::size_t checked = 0;
  for (const auto& path : meshes_in(root)) {
    SCOPED_TRACE(path.string());
    const ReadResult r = read_mesh(path);
    std::unique_ptr<properties::MeshAnalysis> a;
    try {
      a = properties::analyse_mesh(r.mesh);
    } catch (const InvalidMeshError&) {
      continue;  // refused meshes are checked in tests/reference/corpus_structure_test.cpp
    }
    ++checked;
    for (const PropertyResult& p : properties::check_mesh_properties(*a)) EXPECT_EQ(p.violation, "") << p.name;
    if (r.mesh.hex_count() <= law_hexes) {
      for (const PropertyResult& p : properties::check_operation_laws(r.mesh, 7, r.mesh.hex_count() <= dice_hexes))
        EXPECT_EQ(p.violation, "") << p.name;
    }
  }
  return checked;
}

TEST(CatalogueOnCorpus, ShippedMeshes) { EXPECT_GE(check_corpus(testing::shipped_corpus(), 20000, 3000), 10u); }

TEST(CatalogueOnCorpus, SharedMeshes) {
  if (!testing::shared_corpus_present()) GTEST_SKIP() << "shared corpus absent";
  EXPECT_GE(check_corpus(testing::shared_corpus(), 0, 0), 40u);
}

}  // namespace
}  // namespace hexproof
