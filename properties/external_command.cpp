#include "properties/external_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "properties/child_process.h"
#include "reference/mesh/errors.h"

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
      throw UsageError(std::string("the command has no {").append(key).append("} placeholder: ").append(command));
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
  ChildOptions options;
  options.append_log = true;
  ChildProcess child({"/bin/sh", "-c", command}, log_file, options);
  std::optional<ChildOutcome> o;
  auto sleep = std::chrono::milliseconds(1);
  while (!(o = child.poll(timeout_seconds))) {
    std::this_thread::sleep_for(sleep);
    sleep = std::min(sleep * 2, std::chrono::milliseconds(20));
  }
  if (!o->started) return r;
  r.started = true;
  r.timed_out = o->timed_out;
  r.seconds = o->seconds;
  r.wait_error = o->wait_error;  // its status is lost: not "exit 0"
  if (!r.timed_out && r.wait_error.empty()) {
    r.exit_code = o->exit_code;
    r.signal = o->signal;
    // The shell survived its child and passed the signal on as 128 + n.
    if (r.exit_code > 128 && r.exit_code < 160) r.signal = r.exit_code - 128;
  }
  r.log_tail = tail_of(log_file, 2000);
  return r;
}

}  // namespace hexproof::properties
