// Running another program for crosscheck and fuzz: a command template with placeholders
// ({mesh}, {out}, {in}) filled with shell-quoted paths, run through /bin/sh -c in its own
// process group (properties/child_process.h), with its output captured in a log file and a
// timeout after which the whole group is killed.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hexproof::properties {

// Single-quotes `s` for /bin/sh ('it'\''s').
std::string shell_quote(const std::string& s);

// Replaces every {key} of `values` in `command` by the quoted value. Throws UsageError naming
// the first placeholder of `required` that does not occur.
std::string fill_command(const std::string& command, const std::map<std::string, std::string>& values,
                         const std::vector<std::string>& required);

struct CommandResult {
  bool started = false;  // the shell could be spawned
  bool timed_out = false;
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it (also when the shell reported one as exit 128 + n)
  double seconds = 0;
  std::string log_tail;    // the last lines of its stdout and stderr
  std::string wait_error;  // why waitpid failed, when it did (the status is then unknown)

  bool succeeded() const { return started && wait_error.empty() && !timed_out && signal == 0 && exit_code == 0; }
  // "exit 0", "exit 3", "killed by signal 11 (SIGSEGV)", "timed out after 5 s", "could not start",
  // "its status was lost (waitpid: ...)".
  std::string status() const;
};

// "SIGSEGV" for 11 and so on ("signal N" for one without a usual name).
std::string signal_name(int signal);

// Runs `/bin/sh -c command` with stdin from /dev/null and stdout and stderr appended to
// `log_file`. After `timeout_seconds` (> 0) the process group gets SIGKILL. The shell reports a
// child killed by signal n as exit status 128 + n: statuses 129 to 159 are read as signals.
CommandResult run_command(const std::string& command, double timeout_seconds, const std::filesystem::path& log_file);

}  // namespace hexproof::properties
