// Stage timing for long runs: `--progress` prints one "hexproof: stage 0.42 s" line to stderr
// per stage, when it ends, and, once a stage has run for a second, a "hexproof: stage ... 40%
// (1.3 s)" line after each of its steps. Every line is written with a single call, so that no
// other message (a reader's note, another process sharing the terminal) can land inside it.
// Silent otherwise. HEXPROOF_PROGRESS_PERCENT_AFTER (seconds, default 1) moves the threshold,
// for tests.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace hexproof::cli {

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled) {
    if (const char* after = std::getenv("HEXPROOF_PROGRESS_PERCENT_AFTER")) percent_after_s_ = std::atof(after);
  }

  // Starts a stage; a stage still open is ended first, so stages never share a line.
  void begin(const std::string& stage) {
    if (open_) end();
    stage_ = stage;
    open_ = true;
    last_percent_ = -1;
    start_ = std::chrono::steady_clock::now();
  }
  // The open stage has done `fraction` (0..1) of its work: a percentage line once the stage
  // has run longer than the threshold, at most one per whole percent.
  void fraction(double fraction) {
    if (!enabled_ || !open_) return;
    const double s = elapsed();
    const int percent = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 100.0));
    if (s < percent_after_s_ || percent <= last_percent_) return;
    last_percent_ = percent;
    std::fprintf(stderr, "hexproof: %s ... %d%% (%.1f s)\n", stage_.c_str(), percent, s);
    std::fflush(stderr);
  }
  void end() {
    if (!open_) return;
    open_ = false;
    const double s = elapsed();
    if (enabled_) {
      std::fprintf(stderr, "hexproof: %s %.3f s\n", stage_.c_str(), s);
      std::fflush(stderr);
    }
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  bool enabled_;
  bool open_ = false;
  double percent_after_s_ = 1.0;
  int last_percent_ = -1;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hexproof::cli
