// The survey's progress line on stderr: meshes done out of the total, failures, elapsed time
// and an estimate of the time left (from the meshes analysed in this run). On a terminal the
// line is rewritten in place; otherwise one line per finished mesh, each written by one call.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include "properties/child_process.h"

namespace hexproof::cli {

class SurveyProgress {
 public:
  SurveyProgress(bool enabled, std::size_t total, std::size_t skipped)
      : enabled_(enabled),
        tty_(isatty(2) != 0),
        total_(total),
        done_(skipped),
        skipped_(skipped),
        start_(properties::monotonic_seconds()) {
    if (enabled_ && skipped_ > 0)
      std::fprintf(stderr, "survey: %zu of %zu meshes done by an earlier run (results newer than the meshes)\n",
                   skipped_, total_);
  }

  void finished(bool failed, const std::string& file) {
    ++done_;
    failed_ += failed;
    if (!enabled_) return;
    const double elapsed = properties::monotonic_seconds() - start_;
    const std::size_t ran = done_ - skipped_;
    const double left = ran > 0 ? elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_) : 0;
    char line[512];
    std::snprintf(line, sizeof line,
                  "%ssurvey: %zu/%zu done (%zu skipped), %zu failed, %s elapsed, about %s left%s%s%s",
                  tty_ ? "\r\033[K" : "", done_, total_, skipped_, failed_, clock(elapsed).c_str(), clock(left).c_str(),
                  tty_ ? "" : " (", tty_ ? "" : file.c_str(), tty_ ? "" : ")\n");
    std::fputs(line, stderr);
    std::fflush(stderr);
  }
  void close() {
    if (enabled_ && tty_ && done_ > skipped_) std::fputs("\n", stderr);
  }
  std::size_t failed() const { return failed_; }

 private:
  static std::string clock(double seconds) {
    const long s = std::lround(seconds);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    return buf;
  }
  bool enabled_, tty_;
  std::size_t total_, done_, skipped_, failed_ = 0;
  double start_;
};

}  // namespace hexproof::cli
