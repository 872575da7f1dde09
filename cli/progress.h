// Stage timing for long runs: `--progress` prints one "hexproof: stage 0.42 s" line to stderr
// per stage, when it ends, written with a single call so that no other message (a reader's
// note, another process sharing the terminal) can land inside the line. Silent otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace hexproof::cli {

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled) {}

  // Starts a stage; a stage still open is ended first, so stages never share a line.
  void begin(const std::string& stage) {
    if (open_) end();
    stage_ = stage;
    open_ = true;
    start_ = std::chrono::steady_clock::now();
  }
  void end() {
    if (!open_) return;
    open_ = false;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (enabled_) {
      std::fprintf(stderr, "hexproof: %s %.3f s\n", stage_.c_str(), s);
      std::fflush(stderr);
    }
  }

 private:
  bool enabled_;
  bool open_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hexproof::cli
