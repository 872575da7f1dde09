// The temporaries AtomicFile has open, so that a signal ending the process (Ctrl-C, kill)
// removes them instead of leaving `.name.tmp-XXXXXX` files behind. A fixed table: the signal
// handler may not allocate or lock.
#pragma once

namespace hexproof::io {

// Adds / removes a temporary's path (at most kMaxTempPaths at once and kMaxTempPathLength
// bytes each; beyond that a temporary is simply not cleaned up on a signal).
void register_temp(const char* path) noexcept;
void unregister_temp(const char* path) noexcept;

// Installs handlers for SIGINT, SIGTERM and SIGHUP that unlink the registered temporaries and
// then end the process by the same signal. Called once by the hexproof command line.
void remove_temps_on_signals() noexcept;

inline constexpr int kMaxTempPaths = 32;
inline constexpr int kMaxTempPathLength = 4096;

}  // namespace hexproof::io
