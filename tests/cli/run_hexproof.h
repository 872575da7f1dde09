// Running the hexproof binary from a CLI test: its exit code and what it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hexproof::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout (and stderr when merged)
};

// Runs `HEXPROOF_BINARY args` through the shell; stderr joins the output or is discarded.
inline CliRun run_hexproof(const std::string& args, bool merge_stderr = true) {
  const std::string cmd = std::string(HEXPROOF_BINARY) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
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

}  // namespace hexproof::testing
