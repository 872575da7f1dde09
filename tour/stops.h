// The builders of the tour's stops, one per stop, grouped in files by topic.
#pragma once

#include "tour/tour_stop.h"

namespace hexproof::tour {

// stops_dual.cpp
Stop grid_stop();
Stop pillow_stop();
Stop dice_stop();
Stop extract_stop();

}  // namespace hexproof::tour
