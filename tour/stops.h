// The builders of the tour's stops, one per stop, grouped in files by topic.
#pragma once

#include "tour/tour_stop.h"

namespace hexproof::tour {

// stops_dual.cpp
Stop grid_stop();
Stop pillow_stop();
Stop dice_stop();
Stop extract_stop();
// stops_twist.cpp
Stop quarter_turn_stop();
Stop half_turn_stop();
// stops_mitchell.cpp
Stop hex_doublet_stop();
Stop valence2_edge_stop();
Stop face_doublet_stop();
Stop vertex_link_stop();
Stop touching_edge_stop();
// stops_boundary.cpp
Stop surface_capture_stop();
Stop curve_capture_stop();
Stop curve_chords_stop();
// stops_quality.cpp
Stop keystone_stop();
// stops_capture.cpp
Stop cut_stop();
Stop graft_stop();
Stop polycube_stop();

}  // namespace hexproof::tour
