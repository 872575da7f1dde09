// Running the hexproof binary from a CLI test: its exit code and what it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/hexproof_binary.h"

namespace hexproof::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout (and stderr when merged)
};

// Runs a shell command line and collects its exit code and standard output.
inline CliRun run_hexproof_command(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  CliRun r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs `hexproof args` (the binary under test) through the shell; stderr joins the output or is discarded.
inline CliRun run_hexproof(const std::string& args, bool merge_stderr = true) {
  return run_hexproof_command(testing::hexproof_binary() + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null"));
}

// Runs `hexproof args` with nothing in its environment but `env` (`env -i`), stderr merged.
inline CliRun run_hexproof_with_env(const std::string& env, const std::string& args) {
  return run_hexproof_command("env -i " + env + " " + testing::hexproof_binary() + " " + args + " 2>&1");
}

// The whole content of a file the command wrote ("" when it is missing).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Whether a process whose command line contains `tag` is still running. The pattern's first
// letter in brackets keeps it from matching the shell running pgrep.
inline bool process_with(const std::string& tag) {
  const std::string pattern = "[" + tag.substr(0, 1) + "]" + tag.substr(1);
  return std::system(("pgrep -f '" + pattern + "' >/dev/null").c_str()) == 0;
}

// An empty temporary folder path `hexproof-<prefix>-<name>-<tree>` (removed if it existed).
// <tree> is a hash of the test binary's path, so that two build trees (Release and ASan, or two
// checkouts) running the same test at once do not share, and remove, each other's folders.
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  std::error_code ec;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  const std::string tree = std::to_string(std::hash<std::string>{}(exe) % 1000000);
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("hexproof-" + prefix + "-" + name + "-" + tree);
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace hexproof::testing
