#include "validators/validation_report.h"

#include <gtest/gtest.h>

#include <fstream>

#include "generators/grid.h"
#include "support/test_meshes.h"
#include "validators/report_helpers.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

TEST(ValidationReport, FixedKeysScriptsRelyOn) {
  HexMesh m = make_grid(2, 1, 1);
  m.add_vertex(9, 9, 9);
  const nlohmann::json j = to_json(testing::validate_mesh(m));
  EXPECT_EQ(j["mesh"]["vertices"], 13);
  EXPECT_EQ(j["mesh"]["hexes"], 2);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["quality"]["min_scaled_jacobian"], 1.0);
  EXPECT_EQ(j["quality"]["inverted"], 0);
  ASSERT_TRUE(j["checks"].is_array());
  bool seen = false;
  for (const auto& c : j["checks"]) {
    ASSERT_TRUE(c.contains("name") && c.contains("count") && c.contains("examples"));
    if (c["name"] == "unreferenced_vertex") {
      seen = true;
      EXPECT_EQ(c["count"], 1);
      EXPECT_EQ(c["examples"], nlohmann::json::array({12}));
      EXPECT_EQ(c["severity"], "warning");
      EXPECT_EQ(c["passed"], true);
    }
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(j["failed_checks"], nlohmann::json::array());
  EXPECT_EQ(j["warning_checks"], nlohmann::json::array({"unreferenced_vertex", "mitchell_2_every_vertex_in_a_hex"}));
}

TEST(ValidationReport, InvalidReportSaysSo) {
  const nlohmann::json j = to_json(testing::validate_mesh(testing::cubes_sharing_vertex()));
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["failed_checks"].size(), 3u);
}

TEST(ValidationReport, ExamplesAreCappedButCountIsNot) {
  CheckResult c;
  for (std::uint64_t i = 0; i < 25; ++i) c.add(i);
  EXPECT_EQ(c.count, 25u);
  EXPECT_EQ(c.examples.size(), CheckResult::kMaxExamples);
  EXPECT_TRUE(c.failed());
  c.severity = Severity::kWarning;
  EXPECT_FALSE(c.failed());
}

// Every key the schema lists as required is present in a real report, recursively through
// objects and the items of arrays. (Full JSON Schema validation is not available in C++ here;
// this keeps the schema and the writer from drifting apart.)
void expect_required_present(const nlohmann::json& schema, const nlohmann::json& value, const std::string& where) {
  if (schema.contains("required")) {
    for (const auto& key : schema["required"]) {
      EXPECT_TRUE(value.contains(key.get<std::string>())) << where << "." << key.get<std::string>();
    }
  }
  if (schema.contains("properties") && value.is_object()) {
    for (auto it = schema["properties"].begin(); it != schema["properties"].end(); ++it) {
      if (value.contains(it.key())) expect_required_present(it.value(), value[it.key()], where + "." + it.key());
    }
  }
  if (schema.contains("items") && value.is_array()) {
    for (const auto& item : value) expect_required_present(schema["items"], item, where + "[]");
  }
}

TEST(ValidationReport, SchemaRequiredKeysArePresent) {
  std::ifstream in(testing::source_dir() / "docs" / "report.schema.json");
  ASSERT_TRUE(in) << "docs/report.schema.json missing";
  const nlohmann::json schema = nlohmann::json::parse(in);
  for (bool geometry : {true, false}) {
    const nlohmann::json j = to_json(testing::validate_mesh(testing::cubes_sharing_edge(), geometry));
    expect_required_present(schema, j, "report");
  }
}

}  // namespace
}  // namespace hexproof
