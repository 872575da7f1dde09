// `hexproof fuzz`: a meshing or mesh-improvement tool run on generated inputs (hex meshes from
// recipes, or closed triangle surfaces), each output read back and checked by the full
// validator. A crash, a non-zero exit, a timeout, a missing or unreadable output and an
// empty, unreadable or invalid mesh are findings of the tool. Each is shrunk (hex inputs: a
// simpler recipe, then fewer hexes; surfaces: a coarser surface) while the tool fails the same
// way (for an invalid mesh: a failed check in common), and kept in its own folder with the
// smallest input, the output, the tool's log and the validator's report.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace hexproof::properties {

enum class FuzzInput { kHex, kSurface };

struct FuzzOptions {
  std::string mesher;  // command with {in} and {out}
  FuzzInput input = FuzzInput::kHex;
  std::size_t cases = 50;
  std::uint64_t seed = 1;
  std::filesystem::path out_dir = "fuzz-out";
  double timeout_seconds = 60;
  std::string in_extension;             // default .mesh (hex) or .stl (surface)
  std::string out_extension = ".mesh";  // the format the tool is asked to write
  std::size_t max_shrink_runs = 100;    // tool runs spent on shrinking one finding at most
  std::function<void(const std::string&)> progress;
};

struct FuzzFinding {
  std::size_t case_index = 0;  // 1-based
  std::string input;           // the input's description
  // "exit", "signal", "timeout", "no output", "empty output", "unreadable output", "invalid mesh"
  std::string kind;
  std::string details;       // of the shrunk input
  std::string shrunk_input;  // the smallest input that gives the same finding
  std::size_t shrink_steps = 0;
  std::filesystem::path dir;
};

struct FuzzResult {
  std::size_t cases_run = 0;
  std::vector<FuzzFinding> findings;
};

// Throws UsageError when the command lacks {in} or {out}.
FuzzResult run_fuzz(const FuzzOptions& options);

}  // namespace hexproof::properties
