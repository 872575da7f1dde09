// hexproof survey: the shipped corpus surveyed two at a time gives analyze's numbers (and the
// golden files'); a crash, a hang past --timeout and an unreadable mesh are recorded with their
// reasons and do not stop the survey; a survey killed half-way finishes on the next run without
// redoing what was done; the --emit parallel commands run by GNU parallel and merged give the
// plain survey's CSV; the Slurm script has one array task per mesh. (The whole shared corpus is
// surveyed in tests/slow/, label `slow`.)
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/run_hexproof.h"
#include "cli/survey_support.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_hexproof;
using testing::slurp;

fs::path fresh_dir(const std::string& name) { return testing::fresh_dir("survey-test", name); }

const std::string kStandin = testing::source_dir().string() + "/tests/standins/survey_child.sh";

using testing::CsvRow;

// The environment that makes the survey run the stand-in child (tests/standins/survey_child.sh).
std::string standin_env() {
  return "HEXPROOF_SURVEY_EXE='" + kStandin + "' HEXPROOF_STANDIN_REAL='" + testing::hexproof_binary() + "' ";
}
CliRun run_env(const std::string& env, const std::string& args) {
  const std::string cmd = env + testing::hexproof_binary() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  CliRun r;
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void copy_mesh(const fs::path& from, const fs::path& to) {
  fs::create_directories(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

const fs::path kRocket = testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / "Rocket.mesh";
const fs::path kVal3 = testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / "val3.mesh";

TEST(Survey, ShippedCorpusTwoAtATimeGivesAnalyzesNumbersAndTheGoldenOnes) {
  const fs::path out = fresh_dir("shipped");
  const std::string corpus = testing::shipped_corpus().string();
  const CliRun r = run_hexproof("survey '" + corpus + "' -o " + out.string() + " --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // two meshes are invalid, none unreadable
  const auto rows = testing::survey_rows(slurp(out / "survey.csv"));
  ASSERT_EQ(rows.size(), 12u) << slurp(out / "survey.csv");  // every .mesh, .vtk and .ovm of corpus/
  std::size_t golden = 0;
  for (const auto& [file, row] : rows) {
    const auto [report, code] = testing::analyze_report(file);
    ASSERT_FALSE(report.is_discarded()) << file;
    testing::expect_row_matches_report(row, report, code);
    EXPECT_EQ(row.at("group"), fs::path(file).parent_path().filename().string());
    const std::string rel = fs::path(file).lexically_relative(corpus).generic_string();
    std::string name = rel;
    for (std::size_t p; (p = name.find('/')) != std::string::npos;) name.replace(p, 1, "__");
    std::ifstream g(testing::shipped_corpus() / "golden" / (name + ".expected.json"));
    if (!g) continue;
    testing::expect_row_matches_report(row, nlohmann::json::parse(g), code);
    ++golden;
  }
  EXPECT_EQ(golden, 12u);  // every shipped mesh has its golden report
  // The tables and pictures, and a link to every mesh's report.
  const std::string md = slurp(out / "survey.md");
  EXPECT_NE(md.find("## 2023_Zoccheddu_HexBox"), std::string::npos) << md;
  EXPECT_NE(md.find("| " + corpus + "/2023_Zoccheddu_HexBox/Rocket.mesh | 385 | 4 | 4.19 | 12 | 9.81 | 42.69% |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Not analysed"), std::string::npos) << md;
  const std::string html = slurp(out / "index.html");
  for (const auto& e : fs::directory_iterator(out / "meshes")) {
    const std::string n = e.path().filename().string();
    if (n.ends_with(".report.json")) {
      EXPECT_NE(html.find("meshes/" + n), std::string::npos) << n;
    }
  }
  EXPECT_NE(slurp(out / "survey_complexity.svg").find("<circle"), std::string::npos);
  EXPECT_NE(slurp(out / "survey_effectiveness.svg").find("<circle"), std::string::npos);
  // Deterministic: the tables of a second survey into another folder are the same bytes.
  const fs::path again = fresh_dir("shipped-again");
  ASSERT_EQ(run_hexproof("survey '" + corpus + "' -o " + again.string() + " --jobs 1 --quiet").exit_code, 0);
  for (const char* f : {"survey.md", "index.html", "survey_complexity.svg", "survey_effectiveness.svg"})
    EXPECT_EQ(slurp(out / f), slurp(again / f)) << f;
}

TEST(Survey, CrashHangAndUnreadableMeshesAreRecordedAndTheRestGoOn) {
  const fs::path in = fresh_dir("failures-in"), out = fresh_dir("failures-out");
  copy_mesh(kVal3, in / "a" / "good.mesh");
  copy_mesh(kVal3, in / "a" / "crash.mesh");
  copy_mesh(kVal3, in / "b" / "hang-survey-test.mesh");
  fs::create_directories(in / "b");
  std::ofstream(in / "b" / "broken.mesh") << "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n";
  // A list naming a mesh that does not exist, and the folder.
  std::ofstream(in / "list.txt") << "# meshes\na\nb\nmissing.vtk\n";
  const auto start = std::chrono::steady_clock::now();
  const CliRun r =
      run_env(standin_env(), "survey " + (in / "list.txt").string() + " -o " + out.string() + " --jobs 2 --timeout 2");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 1) << r.output;  // some meshes could not be read
  EXPECT_NE(r.output.find("5/5 done"), std::string::npos) << r.output;
  const auto rows = testing::survey_rows(slurp(out / "survey.csv"));
  ASSERT_EQ(rows.size(), 5u) << slurp(out / "survey.csv");
  const CsvRow& crash = rows.at((in / "a" / "crash.mesh").string());
  EXPECT_EQ(crash.at("status"), "crash");
  EXPECT_EQ(crash.at("signal"), "SIGSEGV");
  EXPECT_EQ(crash.at("exit_code"), "");
  EXPECT_EQ(crash.at("reason"), "killed by signal 11 (SIGSEGV)");
  const CsvRow& hang = rows.at((in / "b" / "hang-survey-test.mesh").string());
  EXPECT_EQ(hang.at("status"), "timeout");
  EXPECT_EQ(hang.at("reason"), "timed out after 2 s");
  EXPECT_FALSE(testing::process_with("hang-survey-test.mesh")) << "the hung child's group was not killed";
  const CsvRow& broken = rows.at((in / "b" / "broken.mesh").string());
  EXPECT_EQ(broken.at("status"), "unreadable");
  EXPECT_EQ(broken.at("exit_code"), "2");
  EXPECT_NE(broken.at("reason").find((in / "b" / "broken.mesh").string() + ":"), std::string::npos)
      << broken.at("reason");
  const CsvRow& missing = rows.at((in / "missing.vtk").string());
  EXPECT_EQ(missing.at("status"), "unreadable");
  EXPECT_NE(missing.at("reason").find("missing.vtk"), std::string::npos) << missing.at("reason");
  const CsvRow& good = rows.at((in / "a" / "good.mesh").string());
  EXPECT_EQ(good.at("status"), "valid");
  EXPECT_EQ(good.at("sheets"), "4");  // val3's analysis went through
  EXPECT_EQ(good.at("group"), "a");
  const std::string md = slurp(out / "survey.md");
  EXPECT_NE(md.find("killed by signal 11 (SIGSEGV)"), std::string::npos) << md;
  EXPECT_NE(md.find("timed out after 2 s"), std::string::npos) << md;
}

// In the Memory suite: the sanitizer run leaves it out, as the other address-space caps (ASan
// needs far more address space for its shadow memory).
TEST(Memory, SurveyRecordsAMeshPastItsMemoryLimitAsOutOfMemory) {
  const fs::path out = fresh_dir("memory");
  // glass2 (11602 hexes) needs about 45 MB; 40 MiB of address space is too little.
  const fs::path glass = testing::shipped_corpus() / "2024_Tong_HybridOctreeHex" / "glass2.vtk";
  const CliRun r = run_hexproof("survey " + glass.string() + " " + kVal3.string() + " -o " + out.string() +
                                " --memory-limit 40 --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto rows = testing::survey_rows(slurp(out / "survey.csv"));
  ASSERT_EQ(rows.size(), 2u);
  const CsvRow& row = rows.at(glass.string());
  EXPECT_EQ(row.at("status"), "out of memory");
  EXPECT_EQ(row.at("exit_code"), "2");
  EXPECT_EQ(row.at("reason"), "out of memory while processing " + glass.string());
  EXPECT_GT(std::stol(row.at("peak_memory_kib")), 0);
  EXPECT_EQ(rows.at(kVal3.string()).at("status"), "valid");  // a small mesh fits
}

// Starts `hexproof args` in the background; returns its pid.
pid_t start_background(const std::string& env, const std::string& args, const fs::path& log) {
  const fs::path pid_file = log.string() + ".pid";
  const std::string cmd = "(" + env + testing::hexproof_binary() + " " + args + " > '" + log.string() +
                          "' 2>&1 & echo $! > '" + pid_file.string() + "')";
  if (std::system(cmd.c_str()) != 0) return -1;
  return static_cast<pid_t>(std::stol(slurp(pid_file)));
}

std::size_t records_in(const fs::path& meshes) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(meshes, ec)) {
    const std::string name = e.path().filename().string();
    n += name.ends_with(".json") && !name.ends_with(".report.json");
  }
  return n;
}

TEST(Survey, AKilledSurveyFinishesOnTheNextRunWithoutRedoingDoneMeshes) {
  const fs::path in = fresh_dir("resume-in"), out = fresh_dir("resume-out");
  // Slow meshes: the stand-in sleeps a second before each analysis, so the kill lands mid-way.
  for (int i = 0; i < 6; ++i) copy_mesh(kVal3, in / ("slow-resume-" + std::to_string(i) + ".mesh"));
  const std::string env = standin_env() + "HEXPROOF_STANDIN_DELAY=1 ";
  const pid_t pid = start_background(env, "survey " + in.string() + " -o " + out.string(), out.string() + ".log");
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (records_in(out / "meshes") < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::size_t done = records_in(out / "meshes");
  ASSERT_GE(done, 2u);
  ASSERT_LT(done, 6u) << "the survey ended before it was killed";
  EXPECT_FALSE(testing::process_with("slow-resume-")) << "an analysis outlived the killed survey";
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::directory_iterator(out / "meshes"))
    if (e.path().extension() == ".json" && !e.path().string().ends_with(".report.json"))
      before[e.path().string()] = fs::last_write_time(e.path());
  const CliRun r = run_env(env, "survey " + in.string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("6/6 done (" + std::to_string(done) + " skipped)"), std::string::npos) << r.output;
  for (const auto& [path, time] : before) EXPECT_EQ(fs::last_write_time(path), time) << path << " was redone";
  EXPECT_EQ(testing::survey_rows(slurp(out / "survey.csv")).size(), 6u);
  // A mesh changed after its result is analysed again; the others are not.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::last_write_time(in / "slow-resume-3.mesh", fs::file_time_type::clock::now());
  const CliRun again = run_env(env, "survey " + in.string() + " -o " + out.string());
  EXPECT_NE(again.output.find("6/6 done (5 skipped)"), std::string::npos) << again.output;
}

TEST(Survey, ReportAndExplorerPagesAreLinkedAndTheSurveyFolderIsNotSurveyed) {
  const fs::path in = fresh_dir("pages");
  copy_mesh(kVal3, in / "val3.mesh");
  copy_mesh(kRocket, in / "Rocket.mesh");
  // --reports: each mesh's analyze --out folder, inside the surveyed folder (its .vtu files are
  // not meshes to survey).
  const fs::path out = in / "survey";
  ASSERT_EQ(run_hexproof("survey " + in.string() + " -o " + out.string() + " --reports --quiet").exit_code, 0);
  const CliRun again = run_hexproof("survey " + in.string() + " -o " + out.string() + " --reports");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("2 of 2 meshes done by an earlier run"), std::string::npos) << again.output;
  EXPECT_EQ(testing::survey_rows(slurp(out / "survey.csv")).size(), 2u);
  const std::string html = slurp(out / "index.html");
  for (const char* m : {"val3.mesh", "Rocket.mesh"}) {
    const std::string dir = in.filename().string() + "__" + m;  // <parent>__<name>-<hash>
    const std::size_t at = html.find("href=\"meshes/" + dir);
    ASSERT_NE(at, std::string::npos) << html;
    const std::string folder = html.substr(at + 6, html.find('/', at + 13) - at - 6);  // meshes/<key>
    EXPECT_TRUE(fs::exists(out / folder / "report.md")) << folder;
    EXPECT_NE(html.find("href=\"" + folder + "/explorer.html\""), std::string::npos) << html;
    EXPECT_NE(html.find("href=\"" + folder + "/report.md\""), std::string::npos) << html;
  }
  // --explorer alone: the explorer page made by `hexproof explore`, and no report folder.
  const fs::path out2 = fresh_dir("pages-explorer");
  ASSERT_EQ(
      run_hexproof("survey " + (in / "val3.mesh").string() + " -o " + out2.string() + " --explorer --quiet").exit_code,
      0);
  const auto rows = testing::survey_rows(slurp(out2 / "survey.csv"));
  ASSERT_EQ(rows.size(), 1u);
  std::size_t pages = 0;
  for (const auto& e : fs::directory_iterator(out2 / "meshes")) {
    const std::string n = e.path().filename().string();
    if (!n.ends_with(".explorer.html")) continue;
    ++pages;
    EXPECT_NE(slurp(e.path()).find("<html"), std::string::npos);
    EXPECT_NE(slurp(out2 / "index.html").find("href=\"meshes/" + n + "\""), std::string::npos);
  }
  EXPECT_EQ(pages, 1u);
}

// survey.csv without the columns that differ from run to run.
std::string csv_without_time(const std::string& csv) {
  std::string out;
  for (const auto& row : testing::parse_csv(csv)) {
    for (std::size_t c = 0; c + 2 < row.size(); ++c) out += row[c] + "\x1f";
    out += "\n";
  }
  return out;
}

TEST(Survey, EmitParallelRunByGnuParallelThenMergeGivesThePlainSurveysCsv) {
  const fs::path in = fresh_dir("parallel-in"), plain = fresh_dir("parallel-plain"), spread = fresh_dir("parallel-out");
  for (const char* m : {"Rocket.mesh", "Torus.mesh", "hole.mesh", "val3.mesh"})
    copy_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / m, in / "hexbox" / m);
  copy_mesh(testing::shipped_corpus() / "OpenVolumeMesh_testdata" / "Cylinder.ovm", in / "ovm" / "Cylinder.ovm");
  std::ofstream(in / "ovm" / "broken.vtk") << "# vtk DataFile Version 2.0\nbroken\nASCII\nDATASET POLYDATA\n";
  const CliRun a = run_hexproof("survey " + in.string() + " -o " + plain.string() + " --jobs 2 --quiet");
  ASSERT_EQ(a.exit_code, 1) << a.output;
  const CliRun e = run_hexproof("survey " + in.string() + " -o " + spread.string() + " --emit parallel");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const std::string commands = slurp(spread / "survey.commands");
  EXPECT_EQ(std::count(commands.begin(), commands.end(), '\n'), 6) << commands;
  const std::string parallel = "parallel --jobs 2 --joblog '" + (spread / "joblog").string() + "' < '" +
                               (spread / "survey.commands").string() + "' > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(parallel.c_str())), 1) << "the broken mesh's command fails, the rest succeed";
  EXPECT_FALSE(fs::exists(spread / "survey.csv")) << "the per-mesh commands make no tables";
  const CliRun m = run_hexproof("survey --merge " + spread.string() + " --quiet");
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_EQ(csv_without_time(slurp(spread / "survey.csv")), csv_without_time(slurp(plain / "survey.csv")));
  EXPECT_EQ(slurp(spread / "survey.md"), slurp(plain / "survey.md"));
  // Merged into another folder, the links lead back to the results.
  const fs::path merged = fresh_dir("parallel-merged");
  ASSERT_EQ(run_hexproof("survey --merge " + spread.string() + " -o " + merged.string() + " --quiet").exit_code, 1);
  EXPECT_NE(slurp(merged / "index.html").find("../" + spread.filename().string() + "/meshes/"), std::string::npos)
      << slurp(merged / "index.html");
}

TEST(Survey, SlurmScriptHasOneArrayTaskPerMeshRunningTheSurveyOfThatMesh) {
  const fs::path in = fresh_dir("slurm-in"), out = fresh_dir("slurm-out");
  for (const char* m : {"Rocket.mesh", "Torus.mesh", "val3.mesh"})
    copy_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox" / m, in / m);
  const CliRun e = run_hexproof("survey " + in.string() + " -o " + out.string() +
                                " --emit slurm --jobs 2 --timeout 90 --profile xu2018-code");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const std::string script = slurp(out / "survey.sbatch");
  EXPECT_NE(script.find("\n#SBATCH --array=0-2%2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("\n#SBATCH --time=4\n"), std::string::npos) << script;  // 2 x 90 s + 60 s, in minutes
  EXPECT_EQ(slurp(out / "survey.meshes"), (in / "Rocket.mesh").string() + "\n" + (in / "Torus.mesh").string() + "\n" +
                                              (in / "val3.mesh").string() + "\n");
  EXPECT_NE(
      script.find(" survey --no-tables \"$mesh\" -o '" + out.string() + "' '--profile' 'xu2018-code' '--timeout' '90'"),
      std::string::npos)
      << script;
  // Task 1 of the array, run as Slurm would: the second mesh's result, and only it.
  const int rc =
      std::system(("SLURM_ARRAY_TASK_ID=1 bash '" + (out / "survey.sbatch").string() + "' > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 0);
  EXPECT_EQ(records_in(out / "meshes"), 1u);
  ASSERT_EQ(run_hexproof("survey --merge " + out.string() + " --quiet").exit_code, 0);
  const auto rows = testing::survey_rows(slurp(out / "survey.csv"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows.begin()->first, (in / "Torus.mesh").string());
  const auto [report, code] = testing::analyze_report((in / "Torus.mesh").string(), "--profile xu2018-code");
  testing::expect_row_matches_report(rows.begin()->second, report, code);
}

TEST(Survey, GroupsByARegexAndRefusesBadUsage) {
  const fs::path out = fresh_dir("group");
  const std::string corpus = testing::shipped_corpus().string();
  ASSERT_EQ(
      run_hexproof("survey " + kRocket.string() + " " + kVal3.string() + " '" + corpus +
                   "/OpenVolumeMesh_testdata' -o " + out.string() + " --group 'corpus/([A-Za-z]+|[0-9]+)_' --quiet")
          .exit_code,
      0);
  const auto rows = testing::survey_rows(slurp(out / "survey.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows.at(kRocket.string()).at("group"), "2023");
  EXPECT_EQ(rows.at(corpus + "/OpenVolumeMesh_testdata/Cylinder.ovm").at("group"), "OpenVolumeMesh");
  const CliRun no_out = run_hexproof("survey " + kRocket.string());
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.output.find("-o DIR"), std::string::npos) << no_out.output;
  const CliRun missing = run_hexproof("survey /nonexistent/folder -o " + out.string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/nonexistent/folder: no such file or folder"), std::string::npos) << missing.output;
  const CliRun not_survey = run_hexproof("survey --merge " + corpus);
  EXPECT_EQ(not_survey.exit_code, 2);
  EXPECT_NE(not_survey.output.find("not a survey folder"), std::string::npos) << not_survey.output;
  const CliRun bad_regex = run_hexproof("survey " + kRocket.string() + " -o " + out.string() + " --group '('");
  EXPECT_EQ(bad_regex.exit_code, 2);
  EXPECT_NE(bad_regex.output.find("not a regular expression"), std::string::npos) << bad_regex.output;
}

}  // namespace
}  // namespace hexproof
