// The exit codes of hexproof's commands and what each means, in one place, so that the survey
// (which records the code a child analysis returned) names them in words. A new exit code is
// one more case in exit_code_meaning (and in mesh_was_read when the mesh was read).
#pragma once

#include <string>

namespace hexproof::cli {

inline constexpr int kExitSuccess = 0;      // valid mesh, or success
inline constexpr int kExitInvalid = 1;      // the mesh was read but is invalid (or cannot be analysed)
inline constexpr int kExitUnreadable = 2;   // unreadable input or bad usage
inline constexpr int kExitCannotRun = 127;  // the program could not be started (as a shell reports it)

// Whether a command that ended with `code` read its mesh (valid or not): the survey counts the
// other codes as failures to read or analyse.
inline bool mesh_was_read(int code) { return code == kExitSuccess || code == kExitInvalid; }

// A short word or phrase for an exit code: "valid", "invalid", "unreadable", ..., or "exit N".
inline std::string exit_code_meaning(int code) {
  switch (code) {
    case kExitSuccess:
      return "valid";
    case kExitInvalid:
      return "invalid";
    case kExitUnreadable:
      return "unreadable";
    case kExitCannotRun:
      return "could not start";
    default:
      return "exit " + std::to_string(code);
  }
}

}  // namespace hexproof::cli
