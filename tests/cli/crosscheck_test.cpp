// hexproof crosscheck against stand-in implementations (tests/standins/): hexproof itself
// (agrees), one that miscounts singular curves and one that drops a sheet (disagree, shrunk to
// a small mesh), one that hangs (timeout), and usage errors.
#include <gtest/gtest.h>

#include "cli/run_hexproof.h"
#include "support/test_meshes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace hexproof {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
CliRun hexproof(const std::string& args) { return testing::run_hexproof(args); }

std::string standin(const std::string& script) {
  return std::string("/usr/bin/python3 ") + testing::source_dir().string() + "/tests/standins/" + script + " " + testing::hexproof_binary();
}

using testing::process_with;
fs::path fresh_dir(const std::string& name) { return testing::fresh_dir("crosscheck-test", name); }

// The case folder crosscheck wrote under `dir` (empty when none).
fs::path case_dir_in(const fs::path& dir) {
  if (!fs::exists(dir)) return {};
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_directory() && fs::exists(e.path() / "summary.json")) return e.path();
  }
  return {};
}

nlohmann::json summary_in(const fs::path& dir) {
  const fs::path c = case_dir_in(dir);
  if (c.empty()) return nullptr;
  std::ifstream in(c / "summary.json");
  return nlohmann::json::parse(in);
}

// The released code's documented split of boundary valence-4 curves first shows on a 72-hex
// tet split (no simpler recipe has such a curve of two edges); dropping hexes goes further.
TEST(Crosscheck, TheMeshItselfShrinksBelowTheRecipeFloor) {
  const fs::path out = fresh_dir("split");
  const CliRun r = hexproof("crosscheck --impl '" + standin("split_boundary_curves.py") +
                            " {mesh} {out}' --cases 4 --seed 3 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["outcome"], "disagree");
  EXPECT_LE(s["shrunk_hexes"].get<int>(), 12) << s.dump(2);
  EXPECT_GT(s["dropped_hexes"].get<int>(), 0) << s.dump(2);
  // The written mesh is the shrunk one, and it still disagrees.
  const fs::path c = case_dir_in(out);
  const std::string mesh = (c / "mesh.mesh").string(), again = (out / "again.json").string();
  ASSERT_EQ(std::system((standin("split_boundary_curves.py") + " " + mesh + " " + again).c_str()), 0);
  const CliRun cmp = hexproof("compare " + (c / "reference.json").string() + " " + again);
  EXPECT_EQ(cmp.exit_code, 1) << cmp.output;
  EXPECT_NE(cmp.output.find("singularities.curve_count"), std::string::npos) << cmp.output;
}

// A crash is a failure, shrunk like a disagreement (the same status at every step).
TEST(Crosscheck, ACrashShrinksToo) {
  const fs::path out = fresh_dir("crash");
  const CliRun r = hexproof("crosscheck --impl '" + standin("crash_on_interior_curve.py") +
                            " {mesh} {out}' --cases 30 --seed 8 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["outcome"], "failed");
  EXPECT_LE(s["shrunk_hexes"].get<int>(), 12) << s.dump(2);
  EXPECT_LT(s["shrunk_hexes"].get<int>(), s["first_hexes"].get<int>()) << s.dump(2);
}

// A fault seen only in the dual surfaces (each self-crossing visit drawn as one face) on the
// 9-hex ring with a quarter turn and one pillowed hex: compare finds it through the per-sheet
// dual-surface fields, which it matches through the sheets.
TEST(Compare, MergedCrossingFacesAreFound) {
  const fs::path dir = fresh_dir("crossing-faces");
  fs::create_directories(dir);
  const std::string ring = (dir / "ring.mesh").string(), mesh = (dir / "pillowed.mesh").string();
  ASSERT_EQ(hexproof("generate sweep --cross-section 1 --steps 3 --quarter-turns 1 -o " + ring).exit_code, 0);
  ASSERT_EQ(hexproof("generate pillow " + ring + " --hexes 0 -o " + mesh).exit_code, 0);
  const std::string ref = (dir / "reference.json").string(), other = (dir / "other.json").string();
  ASSERT_EQ(hexproof("analyze " + mesh + " --json " + ref).exit_code, 0);
  ASSERT_EQ(std::system((standin("merge_crossing_faces.py") + " " + mesh + " " + other).c_str()), 0);
  const CliRun r = hexproof("compare " + ref + " " + other);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("dual_surfaces.list.faces: 1 sheets differ"), std::string::npos) << r.output;
}

// A fault seen only in the constraints (every edge counted regular) is found through the
// constraints' per-sheet totals and shrunk to a few hexes.
TEST(Crosscheck, AllEdgesRegularIsFoundAndShrunk) {
  const fs::path out = fresh_dir("regular-edges");
  const CliRun r = hexproof("crosscheck --impl '" + standin("all_edges_regular.py") +
                            " {mesh} {out}' --cases 20 --seed 8 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["outcome"], "disagree");
  EXPECT_LE(s["shrunk_hexes"].get<int>(), 12) << s.dump(2);
  bool regular = false;
  for (const auto& d : s["differences"])
    regular |= d.get<std::string>().rfind("constraints.sheets.regular_edges", 0) == 0;
  EXPECT_TRUE(regular) << s.dump(2);
}

// The same fault met by the search: the random draw rarely crosses a base-complex sheet with
// itself, but case 5 is the featured 9-hex ring, so a short run finds it and shrinks it to a
// handful of hexes.
TEST(Crosscheck, MergedCrossingFacesAreFoundByTheSearch) {
  const fs::path out = fresh_dir("crossing-search");
  const CliRun r = hexproof("crosscheck --impl '" + standin("merge_crossing_faces.py") +
                            " {mesh} {out}' --cases 5 --seed 1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["cases"][0], 5) << s.dump(2);
  EXPECT_LE(s["shrunk_hexes"].get<int>(), 12) << s.dump(2);
  bool faces = false;
  for (const auto& d : s["differences"]) faces |= d.get<std::string>().rfind("dual_surfaces.list.faces", 0) == 0;
  EXPECT_TRUE(faces) << s.dump(2);
}

TEST(Crosscheck, HexproofItselfAgrees) {
  const fs::path out = fresh_dir("self");
  const CliRun r = hexproof("crosscheck --impl '" + testing::hexproof_binary() +
                            " analyze {mesh} --json {out}' --cases 12 --seed 3 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("all 12 cases agree"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written when all agree";
}

TEST(Crosscheck, MiscountedCurvesAreFoundAndShrunk) {
  const fs::path out = fresh_dir("curves");
  const CliRun r = hexproof("crosscheck --impl '" + standin("miscount_curves.py") +
                            " {mesh} {out}' --cases 30 --seed 8 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["outcome"], "disagree");
  // Seed 8 first disagrees on a 192-hex tet-split torus; shrinking across kinds takes it to a
  // handful of hexes (an extruded 3-fan).
  EXPECT_LE(s["shrunk_hexes"].get<int>(), 12) << s.dump(2);
  EXPECT_LT(s["shrunk_hexes"].get<int>(), s["first_hexes"].get<int>()) << s.dump(2);
  EXPECT_GE(s["shrink_steps"].get<int>(), 1) << s.dump(2);
  bool curve_count = false;
  for (const auto& d : s["differences"]) curve_count |= d.get<std::string>().rfind("singularities.curve_count", 0) == 0;
  EXPECT_TRUE(curve_count) << s.dump(2);
  // The folder holds the mesh, both reports, the log and the README; the mesh re-analysed gives
  // the reference report's counts.
  const fs::path case_dir = case_dir_in(out);
  for (const char* f : {"mesh.mesh", "reference.json", "other.json", "impl.log", "README.md", "summary.json"})
    EXPECT_TRUE(fs::exists(case_dir / f)) << case_dir / f;
  const CliRun again =
      hexproof("compare " + (case_dir / "reference.json").string() + " " + (case_dir / "other.json").string());
  EXPECT_EQ(again.exit_code, 1) << again.output;
  // reference.json is what the README says: `hexproof analyze mesh.mesh --json -` in that folder.
  const std::string cmd =
      "cd " + case_dir.string() + " && " + testing::hexproof_binary() + " analyze mesh.mesh --json - 2>/dev/null";
  std::string text;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
    pclose(p);
  }
  std::ifstream ref_in(case_dir / "reference.json", std::ios::binary);
  const std::string ref_text((std::istreambuf_iterator<char>(ref_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(ref_text, text);
  const nlohmann::json ref = nlohmann::json::parse(ref_text);
  for (const char* k : {"dual_surfaces", "constraints", "file", "format"}) EXPECT_TRUE(ref.contains(k)) << k;
}

TEST(Crosscheck, DroppedSheetIsFoundAndShrunk) {
  const fs::path out = fresh_dir("sheet");
  const CliRun r = hexproof("crosscheck --impl '" + standin("drop_sheet.py") +
                            " {mesh} {out}' --cases 30 --seed 9 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_LE(s["shrunk_hexes"].get<int>(), 36) << s.dump(2);
  EXPECT_LT(s["shrunk_hexes"].get<int>(), s["first_hexes"].get<int>()) << s.dump(2);
  bool sheet_count = false;
  for (const auto& d : s["differences"]) sheet_count |= d.get<std::string>().rfind("sheets.count", 0) == 0;
  EXPECT_TRUE(sheet_count) << s.dump(2);
}

TEST(Crosscheck, AHangingImplementationTimesOut) {
  const fs::path out = fresh_dir("sleep");
  const auto start = std::chrono::steady_clock::now();
  const std::string tag = "sleeper-tag-crosscheck-" + std::to_string(getpid());
  const CliRun r =
      hexproof("crosscheck --impl '/usr/bin/python3 " + testing::source_dir().string() +
               "/tests/standins/sleeper.py " + tag + " {mesh} {out}' --cases 3 --timeout 0.5 --out " + out.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null()) << r.output;
  EXPECT_EQ(s["outcome"], "timeout");
  // Every run times out the same way, so shrinking goes all the way: no operation is left.
  EXPECT_EQ(s["shrunk_recipe"].get<std::string>().find('|'), std::string::npos) << s.dump(2);
  EXPECT_LE(s["shrunk_hexes"].get<int>(), s["first_hexes"].get<int>());
  EXPECT_LT(seconds, 60.0);
  EXPECT_FALSE(process_with(tag)) << "the stand-in's child outlived the timeout: its process group was not killed";
}

// A counts-only adapter (tests/standins/counts_only.py) on a real mesh: only its keys are
// compared, the others are named as not compared, and a planted off-by-one is still caught.
TEST(Compare, ACountsOnlyReportAgreesOnRocket) {
  const fs::path dir = fresh_dir("counts");
  fs::create_directories(dir);
  const std::string mesh = testing::source_dir().string() + "/corpus/2023_Zoccheddu_HexBox/Rocket.mesh";
  const std::string ref = (dir / "reference.json").string(), other = (dir / "other.json").string();
  ASSERT_EQ(hexproof("analyze " + mesh + " --json " + ref).exit_code, 0);
  ASSERT_EQ(std::system((standin("counts_only.py") + " " + mesh + " " + other).c_str()), 0);
  const CliRun r = hexproof("compare " + ref + " " + other);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("agree (7 items compared"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not compared (absent from the other report):"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" singularities.curves"), std::string::npos) << r.output;
  // --keys requires what it names; --ignore drops a key.
  EXPECT_EQ(hexproof("compare " + ref + " " + other + " --keys singularities.edges").exit_code, 1);
  EXPECT_EQ(hexproof("compare " + ref + " " + other + " --keys sheets.count,base_complex.links").exit_code, 0);
  EXPECT_EQ(hexproof("compare " + ref + " " + other + " --keys sheets").exit_code, 1);  // sheets.list is absent
  const std::string off = (dir / "off.json").string();
  ASSERT_EQ(std::system((standin("counts_only.py") + " " + mesh + " " + off + " --off-by sheets.count").c_str()), 0);
  const CliRun wrong = hexproof("compare " + ref + " " + off);
  EXPECT_EQ(wrong.exit_code, 1) << wrong.output;
  EXPECT_NE(wrong.output.find("differs: sheets.count: reference 12, other 13"), std::string::npos) << wrong.output;
  EXPECT_EQ(hexproof("compare " + ref + " " + off + " --ignore sheets.count").exit_code, 0);
}

TEST(Crosscheck, ACountsOnlyImplementationAgrees) {
  const fs::path out = fresh_dir("counts-cc");
  const CliRun r =
      hexproof("crosscheck --impl '" + standin("counts_only.py") + " {mesh} {out}' --cases 6 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not compared (absent from the other report): mesh.vertices"), std::string::npos) << r.output;
  const CliRun k = hexproof("crosscheck --impl '" + standin("counts_only.py") +
                            " {mesh} {out} --off-by sheets.count' --cases 3 --ignore sheets --out " + out.string());
  EXPECT_EQ(k.exit_code, 0) << k.output;
}

// Known differences hide nothing else: explained ones are not counted, --keep-going groups the
// rest by the keys that differ and shrinks one case per group.
TEST(Crosscheck, ExplainedDifferencesAndKeepGoing) {
  const fs::path out = fresh_dir("explained");
  fs::create_directories(out);
  const fs::path tsv = out / "known.tsv";
  std::ofstream(tsv) << "# the stand-in counts one curve too many\nkey\trule\treason\n"
                        "singularities.curve_count\tother>reference\tplanted\n";
  const std::string impl = standin("miscount_curves.py") + " {mesh} {out}";
  const CliRun r = hexproof("crosscheck --impl '" + impl + "' --cases 12 --seed 8 --explained " + tsv.string() +
                            " --out " + (out / "a").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("explained differences)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("with explained differences only"), std::string::npos) << r.output;
  // The wrong direction is not explained.
  std::ofstream(tsv) << "key\trule\treason\nsingularities.curve_count\tother<reference\tnot this one\n";
  EXPECT_EQ(hexproof("crosscheck --impl '" + impl + "' --cases 12 --seed 8 --explained " + tsv.string() + " --out " +
                     (out / "b").string())
                .exit_code,
            1);
  // Two kinds of failure: the miscount, and an exit status on the larger meshes.
  const std::string two = impl + "; test $(wc -c < {mesh}) -lt 6000";
  const CliRun k =
      hexproof("crosscheck --impl '" + two + "' --cases 10 --seed 8 --keep-going --max-shrink-runs 20 --quiet --out " +
               (out / "c").string());
  EXPECT_EQ(k.exit_code, 1) << k.output;
  EXPECT_NE(k.output.find("2 group(s) of disagreements"), std::string::npos) << k.output;
  std::size_t dirs = 0;
  for (const auto& e : fs::directory_iterator(out / "c")) dirs += fs::exists(e.path() / "summary.json");
  EXPECT_EQ(dirs, 2u);
  std::ofstream(tsv) << "key\trule\nsingularities.curve_count\tsometimes\n";
  EXPECT_EQ(hexproof("crosscheck --impl '" + impl + "' --explained " + tsv.string()).exit_code, 2);
}

TEST(Crosscheck, UsageErrors) {
  EXPECT_EQ(hexproof("crosscheck").exit_code, 2);
  EXPECT_EQ(hexproof("crosscheck --impl 'true {mesh}'").exit_code, 2);  // no {out}
  EXPECT_EQ(hexproof("crosscheck --impl 'true {mesh} {out}' --cases 0").exit_code, 2);
}

TEST(Crosscheck, AFailingImplementationIsADisagreementNotAnError) {
  const fs::path out = fresh_dir("false");
  const CliRun r = hexproof("crosscheck --impl 'exit 3; {mesh} {out}' --cases 2 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = summary_in(out);
  ASSERT_FALSE(s.is_null());
  EXPECT_EQ(s["outcome"], "failed");
  EXPECT_EQ(s["status"], "exit 3");
}

}  // namespace
}  // namespace hexproof
