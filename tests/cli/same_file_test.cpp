// No command writes over its input, whatever the spelling of the output, and no interrupted
// writer leaves a half-written file: exit 2 names both paths and the input keeps its bytes.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "cli/run_hexproof.h"
#include "generators/grid.h"
#include "reference/io/mesh_io.h"

using namespace hexproof::generators;

extern char** environ;

namespace hexproof {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A folder holding in.mesh (a 2x2x2 grid) and a few other names for it.
struct Spellings {
  fs::path dir;
  std::string bytes;
};
Spellings make_input(const std::string& name, const std::string& file = "in.mesh") {
  Spellings s{testing::fresh_dir("samefile", name), {}};
  fs::create_directories(s.dir);
  write_mesh(make_grid(2, 2, 2), s.dir / file);
  // A comment no writer would reproduce: rewriting the file would lose it.
  if (file == "in.mesh") std::ofstream(s.dir / file, std::ios::app) << "# keep me\n";
  fs::create_hard_link(s.dir / file, s.dir / ("hard_" + file));
  fs::create_symlink(file, s.dir / ("soft_" + file));
  s.bytes = slurp(s.dir / file);
  return s;
}

// Runs hexproof from inside `dir`, so that relative spellings mean what a user typed.
CliRun run_in(const fs::path& dir, const std::string& args) {
  const std::string cmd = "cd '" + dir.string() + "' && " + testing::hexproof_binary() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {};
  CliRun r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

struct Case {
  const char* name;
  const char* file;  // the input's name
  const char* args;  // IN and OUT are replaced
};

const Case kCases[] = {
    {"convert", "in.mesh", "convert IN OUT"},
    {"convert_gz", "in.mesh.gz", "convert IN OUT"},
    {"convert_vtu", "in.vtu", "convert IN OUT"},
    {"analyze_json", "in.mesh", "analyze IN --json OUT"},
    {"validate_json", "in.mesh", "validate IN --json OUT"},
    {"constraints_json", "in.mesh", "constraints IN --json OUT"},
    {"pillow", "in.mesh", "generate pillow --all IN -o OUT"},
    {"relabel", "in.mesh", "generate relabel IN -o OUT"},
    {"mirror_gz", "in.mesh.gz", "generate mirror IN -o OUT"},
    {"dice", "in.vtu", "generate dice --all IN -o OUT"},
    {"explore", "in.mesh", "explore IN -o OUT"},
};

TEST(SameFile, EveryWriterRefusesEverySpellingOfItsInput) {
  for (const Case& c : kCases) {
    const Spellings s = make_input(c.name, c.file);
    const std::string file = c.file;
    for (const std::string& out : {file, "./" + file, "hard_" + file, "soft_" + file, (s.dir / file).string()}) {
      std::string args = c.args;
      args.replace(args.find("IN"), 2, file);
      args.replace(args.find("OUT"), 3, out);
      const CliRun r = run_in(s.dir, args);
      EXPECT_EQ(r.exit_code, 2) << c.name << ": " << args << "\n" << r.output;
      EXPECT_NE(r.output.find("same file"), std::string::npos) << args << "\n" << r.output;
      EXPECT_NE(r.output.find(out), std::string::npos) << args << "\n" << r.output;
      EXPECT_EQ(r.output.find("wrote"), std::string::npos) << args << "\n" << r.output;
      EXPECT_EQ(slurp(s.dir / file), s.bytes) << c.name << ": the input changed after " << args;
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(s.dir), {}), 3) << c.name << ": a file was left behind";
  }
}

TEST(SameFile, AnOutputFolderHoldingTheInputUnderAReportNameIsRefusedBeforeWriting) {
  const fs::path d = testing::fresh_dir("samefile", "outdir");
  fs::create_directories(d / "o");
  write_mesh(make_grid(2, 2, 2), d / "o" / "base_complex.vtu");
  const std::string before = slurp(d / "o" / "base_complex.vtu");
  for (const char* cmd : {"analyze", "constraints"}) {
    const CliRun r = run_in(d, std::string(cmd) + " o/base_complex.vtu --out ./o");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("o/base_complex.vtu"), std::string::npos) << r.output;
    EXPECT_EQ(slurp(d / "o" / "base_complex.vtu"), before);
    EXPECT_EQ(std::distance(fs::directory_iterator(d / "o"), {}), 1) << cmd << " wrote into the folder";
  }
  // A link in the folder to an input elsewhere is caught the same way.
  write_mesh(make_grid(2, 2, 2), d / "elsewhere.vtu");
  fs::create_symlink("../elsewhere.vtu", d / "o" / "features.vtu");
  const CliRun r = run_in(d, "constraints elsewhere.vtu --out o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("elsewhere.vtu"), std::string::npos) << r.output;
}

TEST(SameFile, AnotherFileWithTheSameBytesIsNotRefused) {
  const Spellings s = make_input("copy", "in.mesh");
  fs::copy_file(s.dir / "in.mesh", s.dir / "copy.mesh");
  const CliRun r = run_in(s.dir, "convert in.mesh copy.mesh");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(s.dir / "in.mesh"), s.bytes);
}

pid_t spawn_hexproof(const std::vector<std::string>& args) {
  std::vector<std::string> storage = {testing::hexproof_binary()};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawn(&pid, testing::hexproof_binary().c_str(), &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Kills convert at moments spread over its run: the output is always the old file or the
// complete new one, and a terminated writer leaves no temporary.
TEST(AtomicWrites, AConvertKilledAtAnyMomentLeavesTheOldOutputIntact) {
  const fs::path d = testing::fresh_dir("samefile", "kill");
  fs::create_directories(d);
  write_mesh(make_grid(50, 50, 50), d / "big.vtu");
  const std::string old_text = "an older output\n";
  const fs::path out = d / "out.mesh";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(testing::run_hexproof("convert " + (d / "big.vtu").string() + " " + out.string()).exit_code, 0);
  const auto full = std::chrono::steady_clock::now() - start;
  const std::string new_text = slurp(out);
  ASSERT_GT(new_text.size(), 1000000u);
  int killed_mid_run = 0;
  for (int step = 1; step <= 10; ++step) {
    std::ofstream(out, std::ios::binary | std::ios::trunc) << old_text;
    const pid_t pid = spawn_hexproof({"convert", (d / "big.vtu").string(), out.string()});
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(full * step / 11);
    ::kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    if (WIFSIGNALED(status)) ++killed_mid_run;
    const std::string now = slurp(out);
    EXPECT_TRUE(now == old_text || now == new_text)
        << "step " << step << ": a partial output of " << now.size() << " bytes";
    EXPECT_EQ(std::distance(fs::directory_iterator(d), {}), 2) << "step " << step << ": a temporary was left";
  }
  EXPECT_GT(killed_mid_run, 0) << "no run was interrupted; the test did not test anything";
}

}  // namespace
}  // namespace hexproof
