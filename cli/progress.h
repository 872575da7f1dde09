// Stage timing for long runs: `--progress` prints "stage ... 0.42 s" lines to stderr, so a
// user of a ten-million-hex mesh sees where the time goes. Silent otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace hexproof::cli {

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled) {}

  void begin(const std::string& stage) {
    stage_ = stage;
    start_ = std::chrono::steady_clock::now();
    if (enabled_) std::fprintf(stderr, "hexproof: %s ...", stage.c_str());
    if (enabled_) std::fflush(stderr);
  }
  void end() {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (enabled_) std::fprintf(stderr, " %.3f s\n", s);
  }

 private:
  bool enabled_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hexproof::cli
