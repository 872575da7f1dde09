// A child process started without a shell in its own process group, watched without blocking
// (so that several run at once), killed as a whole group on timeout, and reaped with wait4 for
// its peak memory. What crosscheck and fuzz (run_command) and the survey run other programs
// with. Linux: the child also dies with its parent (PR_SET_PDEATHSIG), so a killed caller
// leaves nothing running.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hexproof::properties {

// How a finished child ended.
struct ChildOutcome {
  bool started = false;     // fork and exec succeeded
  std::string start_error;  // why not, when it did not start
  bool timed_out = false;   // killed after the timeout
  int exit_code = -1;       // when it exited
  int signal = 0;           // when a signal ended it
  double seconds = 0;
  long peak_memory_kib = 0;  // ru_maxrss of the child
  std::string wait_error;    // why wait4 failed, when it did (the status is then unknown)
};

struct ChildOptions {
  long memory_limit_mib = 0;  // > 0: its address space is capped (RLIMIT_AS), so that an
                              // allocation past it fails inside the child
  bool append_log = false;    // append to the log file instead of replacing it
};

class ChildProcess {
 public:
  // Runs argv[0] (a path, not searched on PATH) with stdin from /dev/null and stdout and
  // stderr written to `log_file`. A failure to start is reported by poll() (started false).
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
               const ChildOptions& options = {});
  ~ChildProcess();  // kills the group if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The outcome once the child has ended (after `timeout_seconds` > 0 the group gets SIGKILL
  // and the outcome says timed_out); nullopt while it runs. Never blocks.
  std::optional<ChildOutcome> poll(double timeout_seconds);

 private:
  pid_t pid_ = -1;
  double start_ = 0;
  bool done_ = false;
  std::string start_error_;
};

// Seconds on a monotonic clock.
double monotonic_seconds();

}  // namespace hexproof::properties
