#include "cli/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

namespace hexproof::cli {

double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

// In the forked child, before exec: only async-signal-safe calls. Exit 127 when the program
// cannot be run, as a shell does.
[[noreturn]] void exec_child(char* const* argv, const char* log, long memory_limit_mib, pid_t parent) {
  setpgid(0, 0);  // its own group, so that a timeout kills whatever it started too
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0) _exit(127);
  dup2(in, 0);
  dup2(out, 1);
  dup2(out, 2);
  if (memory_limit_mib > 0) {
    const rlim_t bytes = static_cast<rlim_t>(memory_limit_mib) << 20;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }
  execv(argv[0], argv);
  _exit(127);
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
                           long memory_limit_mib) {
  // Everything the child needs is built before fork: it may not allocate afterwards.
  std::vector<std::string> args = argv;
  std::vector<char*> ptrs;
  for (std::string& a : args) ptrs.push_back(a.data());
  ptrs.push_back(nullptr);
  const std::string log = log_file.string();
  const pid_t parent = getpid();
  start_ = monotonic_seconds();
  pid_ = fork();
  if (pid_ == 0) exec_child(ptrs.data(), log.c_str(), memory_limit_mib, parent);
  if (pid_ > 0) setpgid(pid_, pid_);  // also from this side, so that kill(-pid) works at once
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !done_) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

std::optional<ChildOutcome> ChildProcess::poll(double timeout_seconds) {
  ChildOutcome o;
  if (pid_ < 0) {
    done_ = true;
    return o;  // fork failed
  }
  if (done_) return std::nullopt;
  int status = 0;
  rusage usage{};
  pid_t w = wait4(pid_, &status, WNOHANG, &usage);
  while (w < 0 && errno == EINTR) w = wait4(pid_, &status, WNOHANG, &usage);
  const double elapsed = monotonic_seconds() - start_;
  if (w == 0) {
    if (timeout_seconds <= 0 || elapsed < timeout_seconds) return std::nullopt;
    kill(-pid_, SIGKILL);
    w = wait4(pid_, &status, 0, &usage);
    o.timed_out = true;
  }
  done_ = true;
  kill(-pid_, SIGKILL);  // whatever the child left behind in its group goes too
  o.seconds = elapsed;
  if (w != pid_) return o;
  o.peak_memory_kib = usage.ru_maxrss;
  if (o.timed_out) {
    o.started = true;
  } else if (WIFEXITED(status)) {
    o.exit_code = WEXITSTATUS(status);
    o.started = o.exit_code != 127;
  } else if (WIFSIGNALED(status)) {
    o.signal = WTERMSIG(status);
    o.started = true;
  }
  return o;
}

}  // namespace hexproof::cli
