#include "tour/tour_stop.h"

#include <stdexcept>
#include <utility>

#include "reference/mesh/errors.h"
#include "tour/stops.h"

namespace hexproof::tour {
namespace {

using Builder = Stop (*)();
const std::vector<std::pair<std::string, Builder>>& builders() {
  static const std::vector<std::pair<std::string, Builder>> all{{"grid", grid_stop},
                                                                {"pillow", pillow_stop},
                                                                {"dice", dice_stop},
                                                                {"extract", extract_stop},
                                                                {"quarter-turn", quarter_turn_stop},
                                                                {"half-turn", half_turn_stop},
                                                                {"hex-doublet", hex_doublet_stop},
                                                                {"valence-2-edge", valence2_edge_stop},
                                                                {"face-doublet", face_doublet_stop},
                                                                {"vertex-link", vertex_link_stop},
                                                                {"touching-edge", touching_edge_stop},
                                                                {"surface-capture", surface_capture_stop},
                                                                {"curve-capture", curve_capture_stop},
                                                                {"curve-chords", curve_chords_stop},
                                                                {"keystone", keystone_stop},
                                                                {"cut", cut_stop},
                                                                {"graft", graft_stop},
                                                                {"polycube", polycube_stop}};
  return all;
}

}  // namespace

const std::vector<std::string>& stop_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, build] : builders()) out.push_back(name);
    return out;
  }();
  return names;
}

Stop make_stop(std::string_view name) {
  for (const auto& [n, build] : builders()) {
    if (n == name) return build();
  }
  std::string known;
  for (const std::string& n : stop_names()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("no tour stop '" + std::string(name) + "' (the stops: " + known + ")");
}

}  // namespace hexproof::tour
