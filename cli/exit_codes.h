// The exit codes of every hexproof command, in one place (scripts and `survey` map them to
// words): what happened to the input, not which command ran.
#pragma once

#include <string>

namespace hexproof::cli {

inline constexpr int kExitSuccess = 0;     // valid mesh, or the command succeeded
inline constexpr int kExitInvalid = 1;     // read and checked (or analysed): the mesh is invalid
inline constexpr int kExitUnreadable = 2;  // unreadable input or bad usage
inline constexpr int kExitRefused = 3;     // read, but its structure cannot be analysed

// One line for --help and the README.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 valid / success, 1 mesh read but invalid, 2 unreadable input or bad usage, "
    "3 mesh read but its structure cannot be analysed (the reason is printed first).";

// The line a refusing command prints right after "file:", before any validation detail.
inline std::string refusal_line(const std::string& reason) {
  return "analysis: refused (exit " + std::to_string(kExitRefused) + "): " + reason + "\n";
}

}  // namespace hexproof::cli
