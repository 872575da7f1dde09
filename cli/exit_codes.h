// The exit codes of every hexproof command and what each means, in one place: scripts, --help
// and the survey (which records the code a child analysis returned) name them alike. A new
// exit code is one more constant here and one more case in exit_code_meaning (and in
// mesh_was_read when the mesh was read).
#pragma once

#include <string>

namespace hexproof::cli {

inline constexpr int kExitSuccess = 0;      // valid mesh, or the command succeeded
inline constexpr int kExitInvalid = 1;      // read and checked (or analysed): the mesh is invalid
inline constexpr int kExitUnreadable = 2;   // unreadable input or bad usage
inline constexpr int kExitRefused = 3;      // read, but its structure cannot be analysed
inline constexpr int kExitInternal = 4;     // a bug in hexproof: an internal invariant failed
inline constexpr int kExitCannotRun = 127;  // the program could not be started (as a shell reports it)

// One line for --help and the README.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 valid / success, 1 mesh read but invalid, 2 unreadable input or bad usage, "
    "3 mesh read but its structure cannot be analysed (the reason is printed first), "
    "4 internal error (a bug in hexproof: please report it).";

// The line a refusing command prints right after "file:", before any validation detail.
inline std::string refusal_line(const std::string& reason) {
  return "analysis: refused (exit " + std::to_string(kExitRefused) + "): " + reason + "\n";
}

// Whether a command that ended with `code` read its mesh (valid, invalid or refused): the
// survey counts the other codes as failures to read.
inline bool mesh_was_read(int code) { return code == kExitSuccess || code == kExitInvalid || code == kExitRefused; }

// A short word or phrase for an exit code: "valid", "invalid", "unreadable", ..., or "exit N".
inline std::string exit_code_meaning(int code) {
  switch (code) {
    case kExitSuccess:
      return "valid";
    case kExitInvalid:
      return "invalid";
    case kExitUnreadable:
      return "unreadable";
    case kExitRefused:
      return "refused";
    case kExitInternal:
      return "internal error";
    case kExitCannotRun:
      return "could not start";
    default:
      return "exit " + std::to_string(code);
  }
}

}  // namespace hexproof::cli
