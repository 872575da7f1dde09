#include "reference/io/temp_registry.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace hexproof::io {
namespace {

enum Slot : int { kFree = 0, kFilling = 1, kActive = 2 };

struct Entry {
  std::atomic<int> state{kFree};
  char path[kMaxTempPathLength];
};
Entry g_entries[kMaxTempPaths];

extern "C" void remove_temps_and_reraise(int sig) {
  for (Entry& e : g_entries) {
    if (e.state.load() == kActive) ::unlink(e.path);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void register_temp(const char* path) noexcept {
  const std::size_t n = std::strlen(path);
  if (n >= static_cast<std::size_t>(kMaxTempPathLength)) return;
  for (Entry& e : g_entries) {
    int expected = kFree;
    if (!e.state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(e.path, path, n + 1);
    e.state.store(kActive);
    return;
  }
}

void unregister_temp(const char* path) noexcept {
  for (Entry& e : g_entries) {
    if (e.state.load() == kActive && std::strcmp(e.path, path) == 0) {
      e.state.store(kFree);
      return;
    }
  }
}

void remove_temps_on_signals() noexcept {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temps_and_reraise);
}

}  // namespace hexproof::io
