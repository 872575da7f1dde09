#include "properties/external_command.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace hexproof::properties {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  q += "'";
  return q;
}

std::string fill_command(const std::string& command, const std::map<std::string, std::string>& values,
                         const std::vector<std::string>& required) {
  for (const std::string& key : required) {
    if (command.find("{" + key + "}") == std::string::npos)
      throw std::invalid_argument("the command has no {" + key + "} placeholder: " + command);
  }
  std::string out;
  for (std::size_t i = 0; i < command.size();) {
    bool replaced = false;
    if (command[i] == '{') {
      for (const auto& [key, value] : values) {
        const std::string ph = "{" + key + "}";
        if (command.compare(i, ph.size(), ph) == 0) {
          out += shell_quote(value);
          i += ph.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += command[i++];
  }
  return out;
}

std::string CommandResult::status() const {
  if (!started) return "could not start";
  if (!wait_error.empty()) return "its status was lost (waitpid: " + wait_error + ")";
  if (timed_out) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "timed out after %.2f s", seconds);
    return buf;
  }
  if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + signal_name(signal) + ")";
  return "exit " + std::to_string(exit_code);
}

std::string signal_name(int signal) {
  static const char* const names[] = {nullptr,    "SIGHUP",  "SIGINT",    "SIGQUIT", "SIGILL",  "SIGTRAP",   "SIGABRT",
                                      "SIGBUS",   "SIGFPE",  "SIGKILL",   "SIGUSR1", "SIGSEGV", "SIGUSR2",   "SIGPIPE",
                                      "SIGALRM",  "SIGTERM", "SIGSTKFLT", "SIGCHLD", "SIGCONT", "SIGSTOP",   "SIGTSTP",
                                      "SIGTTIN",  "SIGTTOU", "SIGURG",    "SIGXCPU", "SIGXFSZ", "SIGVTALRM", "SIGPROF",
                                      "SIGWINCH", "SIGIO",   "SIGPWR",    "SIGSYS"};
  if (signal > 0 && signal < static_cast<int>(sizeof names / sizeof names[0])) return names[signal];
  return "signal " + std::to_string(signal);
}

namespace {

std::string tail_of(const std::filesystem::path& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.size() > max_bytes) text = "..." + text.substr(text.size() - max_bytes);
  return text;
}

}  // namespace

CommandResult run_command(const std::string& command, double timeout_seconds, const std::filesystem::path& log_file) {
  CommandResult r;
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attr);
  const std::string log = log_file.string();
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  // Its own process group, so that a timeout kills the shell and everything it started.
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  std::string sh = "/bin/sh", dash_c = "-c", cmd = command;
  char* argv[] = {sh.data(), dash_c.data(), cmd.data(), nullptr};
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, "/bin/sh", &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) return r;
  r.started = true;
  int status = 0;
  auto sleep = std::chrono::milliseconds(1);
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      // Its status is lost: not "exit 0". The group is killed so that nothing is left running.
      r.wait_error = std::strerror(errno);
      kill(-pid, SIGKILL);
      break;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (timeout_seconds > 0 && elapsed >= timeout_seconds) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(sleep);
    sleep = std::min(sleep * 2, std::chrono::milliseconds(20));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.timed_out && r.wait_error.empty()) {
    // Children the shell left behind in the group go too.
    kill(-pid, SIGKILL);
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    // The shell survived its child and passed the signal on as 128 + n.
    if (r.exit_code > 128 && r.exit_code < 160) r.signal = r.exit_code - 128;
  }
  r.log_tail = tail_of(log_file, 2000);
  return r;
}

}  // namespace hexproof::properties
