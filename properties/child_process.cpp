#include "properties/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace hexproof::properties {

double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

// In the forked child, before exec: only async-signal-safe calls. A failure writes errno to
// `report` (closed on a successful exec, so the parent reads nothing then).
[[noreturn]] void exec_child(char* const* argv, const char* log, const ChildOptions& o, pid_t parent, int report) {
  setpgid(0, 0);  // its own group, so that a timeout kills whatever it started too
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(log, O_WRONLY | O_CREAT | (o.append_log ? O_APPEND : O_TRUNC), 0644);
  if (in >= 0 && out >= 0) {
    dup2(in, 0);
    dup2(out, 1);
    dup2(out, 2);
    if (o.memory_limit_mib > 0) {
      const rlim_t bytes = static_cast<rlim_t>(o.memory_limit_mib) << 20;
      const rlimit limit{bytes, bytes};
      setrlimit(RLIMIT_AS, &limit);
    }
    execv(argv[0], argv);
  }
  const int e = errno;
  [[maybe_unused]] const ssize_t n = write(report, &e, sizeof e);
  _exit(127);
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
                           const ChildOptions& options) {
  // Everything the child needs is built before fork: it may not allocate afterwards.
  std::vector<std::string> args = argv;
  std::vector<char*> ptrs;
  ptrs.reserve(args.size() + 1);
  for (std::string& a : args) ptrs.push_back(a.data());
  ptrs.push_back(nullptr);
  const std::string log = log_file.string();
  const pid_t parent = getpid();
  int report[2];
  if (args.empty() || pipe2(report, O_CLOEXEC) != 0) {
    start_error_ = args.empty() ? "no program given" : std::strerror(errno);
    return;
  }
  start_ = monotonic_seconds();
  pid_ = fork();
  if (pid_ == 0) exec_child(ptrs.data(), log.c_str(), options, parent, report[1]);
  close(report[1]);
  if (pid_ < 0) {
    start_error_ = std::strerror(errno);
  } else {
    setpgid(pid_, pid_);  // also from this side, so that kill(-pid) works at once
    int e = 0;
    ssize_t n;
    while ((n = read(report[0], &e, sizeof e)) < 0 && errno == EINTR) {
    }
    if (n == static_cast<ssize_t>(sizeof e)) start_error_ = "cannot run " + args[0] + ": " + std::strerror(e);
  }
  close(report[0]);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !done_) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

std::optional<ChildOutcome> ChildProcess::poll(double timeout_seconds) {
  if (done_) return std::nullopt;
  ChildOutcome o;
  o.start_error = start_error_;
  if (pid_ < 0) {
    done_ = true;
    return o;  // fork failed
  }
  int status = 0;
  rusage usage{};
  pid_t w = wait4(pid_, &status, WNOHANG, &usage);
  while (w < 0 && errno == EINTR) w = wait4(pid_, &status, WNOHANG, &usage);
  const double elapsed = monotonic_seconds() - start_;
  if (w == 0) {
    if (timeout_seconds <= 0 || elapsed < timeout_seconds) return std::nullopt;
    kill(-pid_, SIGKILL);
    while ((w = wait4(pid_, &status, 0, &usage)) < 0 && errno == EINTR) {
    }
    o.timed_out = true;
  }
  if (w < 0) o.wait_error = std::strerror(errno);  // e.g. SIGCHLD ignored: the kernel reaped it
  done_ = true;
  kill(-pid_, SIGKILL);  // whatever the child left behind in its group goes too
  o.seconds = elapsed;
  o.started = start_error_.empty();
  if (w != pid_) return o;
  o.peak_memory_kib = usage.ru_maxrss;
  if (o.timed_out) return o;
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  return o;
}

}  // namespace hexproof::properties
