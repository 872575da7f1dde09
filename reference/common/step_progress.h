// How far a long stage has got: a stage made of several steps calls `done(fraction)` after each
// one (fraction of the stage's work, in [0, 1]). Empty by default, so a stage that nobody
// watches pays one branch per step.
#pragma once

#include <functional>

namespace hexproof::detail {

struct StepProgress {
  std::function<void(double fraction)> sink;
  void done(double fraction) const {
    if (sink) sink(fraction);
  }
};

}  // namespace hexproof::detail
