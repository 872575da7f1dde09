// hexproof fuzz against stand-in meshers (tests/standins/): one that inverts a hex on some
// inputs (findings kept with input, output, log and validation report), one that hangs
// (timeouts), and usage errors.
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

std::string script(const std::string& name) {
  return std::string("/usr/bin/python3 ") + testing::source_dir().string() + "/tests/standins/" + name;
}

using testing::process_with;
fs::path fresh_dir(const std::string& name) { return testing::fresh_dir("fuzz-test", name); }

std::size_t lines_in(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

void expect_flaky_findings(const std::string& input, const std::string& ext, const std::string& extra = "") {
  const fs::path out = fresh_dir("flaky-" + input);
  const CliRun r = hexproof("fuzz --mesher '" + script("flaky_mesher.py") + " {in} {out}' --input " + input +
                            " --cases 12 --seed 2 --out " + out.string() + extra);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  ASSERT_TRUE(fs::exists(out / "findings.tsv")) << r.output;
  const std::size_t findings = lines_in(out / "findings.tsv") - 1;
  // The stand-in inverts a hex on inputs with an odd CRC: some, not all, of 12.
  EXPECT_GT(findings, 0u) << r.output;
  EXPECT_LT(findings, 12u) << r.output;
  std::size_t dirs = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (!e.is_directory()) continue;
    ++dirs;
    EXPECT_TRUE(fs::exists(e.path() / ("input" + ext))) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "output.mesh")) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "mesher.log")) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "README.md")) << e.path();
    std::ifstream in(e.path() / "validation.json");
    const nlohmann::json v = nlohmann::json::parse(in);
    EXPECT_FALSE(v["valid"].get<bool>());
    EXPECT_GE(v["quality"]["inverted"].get<int>(), 1) << e.path();
    // The kept output is what the validator rejected: hexproof validate agrees.
    EXPECT_EQ(hexproof("validate " + (e.path() / "output.mesh").string()).exit_code, 1);
  }
  EXPECT_EQ(dirs, findings);
  EXPECT_NE(r.output.find("fuzz: 12 cases, " + std::to_string(findings) + " findings"), std::string::npos) << r.output;
}

TEST(Fuzz, HexInputsInvertedElementsAreFindings) { expect_flaky_findings("hex", ".mesh"); }
TEST(Fuzz, SurfaceInputsInvertedElementsAreFindings) {
  expect_flaky_findings("surface", ".off", " --surface-format off");
}

// Findings are shrunk: the inverted hex of the hex stand-in needs no more than one hex.
TEST(Fuzz, FindingsAreShrunk) {
  const fs::path out = fresh_dir("shrunk");
  const CliRun r = hexproof("fuzz --mesher '" + script("flaky_mesher.py") +
                            " {in} {out}' --input hex --cases 8 --seed 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("  shrunk to "), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(out)) {
    if (!e.is_directory()) continue;
    const CliRun v = testing::run_hexproof("validate " + (e.path() / "input.mesh").string() + " --json -", false);
    const nlohmann::json j = nlohmann::json::parse(v.output);
    EXPECT_LE(j["mesh"]["hexes"].get<int>(), 8) << e.path();
    EXPECT_TRUE(j["valid"].get<bool>()) << "the shrunk input is a valid mesh: " << e.path();
  }
}

TEST(Fuzz, SurfaceFormats) {
  for (const char* f : {"stl", "obj", "mesh"}) {
    const fs::path out = fresh_dir(std::string("format-") + f);
    const CliRun r =
        hexproof("fuzz --mesher 'true {in} {out}' --input surface --cases 1 --max-shrink-runs 0 --surface-format " +
                 std::string(f) + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(fs::exists(out / "case-1" / (std::string("input.") + f))) << r.output;
  }
  // The default is STL, which every mesher reads.
  const fs::path out = fresh_dir("format-default");
  hexproof("fuzz --mesher 'true {in} {out}' --input surface --cases 1 --max-shrink-runs 0 --out " + out.string());
  EXPECT_TRUE(fs::exists(out / "case-1" / "input.stl"));
  EXPECT_EQ(hexproof("fuzz --mesher 'true {in} {out}' --input surface --surface-format ply").exit_code, 2);
}

TEST(Fuzz, EmptyOutputIsItsOwnFinding) {
  const fs::path out = fresh_dir("empty");
  const CliRun r = hexproof("fuzz --mesher 'true {in}; : > {out}' --input hex --cases 1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("1 empty output"), std::string::npos) << r.output;
  const CliRun none = hexproof(
      "fuzz --mesher 'true {in}; printf \"MeshVersionFormatted 2\\nDimension 3\\nVertices\\n0\\nEnd\\n\" > {out}' "
      "--input hex --cases 1 --out " +
      out.string());
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_NE(none.output.find("the output has no hex"), std::string::npos) << none.output;
}

// A crash under the shell shows as exit 139: it is reported as the signal, by name.
TEST(Fuzz, ACrashUnderTheShellIsNamed) {
  const fs::path out = fresh_dir("segv");
  const CliRun r = hexproof(
      "fuzz --mesher '/usr/bin/python3 -c \"import os, signal; os.kill(os.getpid(), signal.SIGSEGV)\" "
      "{in} {out}; exit $?' --input hex --cases 1 --out " +
      out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("killed by signal 11 (SIGSEGV)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 signal"), std::string::npos) << r.output;
}

TEST(Fuzz, ACopyingMesherHasNoFindings) {
  const fs::path out = fresh_dir("copy");
  const CliRun r = hexproof("fuzz --mesher 'cp {in} {out}' --input hex --cases 8 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fuzz: 8 cases, 0 findings"), std::string::npos) << r.output;
}

TEST(Fuzz, AHangingMesherTimesOutAndIsAFinding) {
  const fs::path out = fresh_dir("sleep");
  const auto start = std::chrono::steady_clock::now();
  const std::string tag = "sleeper-tag-fuzz-" + std::to_string(getpid());
  const CliRun r = hexproof("fuzz --mesher '" + script("sleeper.py") + " " + tag +
                            " {in} {out}' --input surface --cases 2 --timeout 0.5 --out " + out.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("2 timeout"), std::string::npos) << r.output;
  EXPECT_LT(seconds, 30.0);
  EXPECT_FALSE(process_with(tag)) << "the stand-in's child outlived the timeout: its process group was not killed";
}

TEST(Fuzz, CrashesAndMissingOutputAreFindings) {
  const fs::path out = fresh_dir("crash");
  const CliRun r = hexproof("fuzz --mesher 'kill -SEGV $$; {in} {out}' --input hex --cases 1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("1 signal"), std::string::npos) << r.output;
  const CliRun none = hexproof("fuzz --mesher 'true {in} {out}' --input hex --cases 1 --out " + out.string());
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_NE(none.output.find("1 no output"), std::string::npos) << none.output;
}

// Why, not only what: the vertices written at another vertex's point are named as the cause.
TEST(Fuzz, CausesAreNamed) {
  const fs::path out = fresh_dir("causes");
  const CliRun r = hexproof("fuzz --mesher '" + script("origin_mesher.py") +
                            " {in} {out}' --input hex --cases 3 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("inverted_hex (1); likely causes: coincident_vertices (2)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("boundary_vertex_off_input_boundary ("), std::string::npos) << r.output;
  std::ifstream in(out / "case-1" / "validation.json");
  const nlohmann::json v = nlohmann::json::parse(in);
  bool named = false;
  for (const auto& c : v["checks"]) named |= c["name"] == "coincident_vertices" && c["count"].get<int>() == 2;
  EXPECT_TRUE(named) << v.dump(1);
}

TEST(Fuzz, UsageErrors) {
  EXPECT_EQ(hexproof("fuzz --input hex").exit_code, 2);
  EXPECT_EQ(hexproof("fuzz --mesher 'cp {in} {out}'").exit_code, 2);               // no --input
  EXPECT_EQ(hexproof("fuzz --mesher 'cp {in} {out}' --input tets").exit_code, 2);  // unknown input
  EXPECT_EQ(hexproof("fuzz --mesher 'cp {in}' --input hex").exit_code, 2);         // no {out}
}

}  // namespace
}  // namespace hexproof
