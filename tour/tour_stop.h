// The stops of the teaching tour (`hexproof tour`, docs/tour.md): each a small mesh built by
// the generators (or by hand, for the invalid ones), the text the page shows beside it, and
// which of its elements the page highlights.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "reference/analysis/analysis.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::tour {

// What a stop's page highlights: base-complex sheets (shown alone, their components lit), the
// failed check whose offending elements are marked (empty: none), and fine dual sheets (drawn
// as their dual surfaces, one mid-quad per hex crossing).
struct Highlight {
  std::vector<std::uint32_t> sheets;  // increasing
  std::string check;
  std::vector<std::uint32_t> fine_sheets;  // FineDual numbering, increasing
  // A feature of the constraints view selected as if clicked: "surface", "curve" or "vertex"
  // (empty: none) and its index in the report's list of that kind.
  std::string feature_kind = {};
  std::uint32_t feature_index = 0;
};

struct StopText {
  std::string title;                 // a few words
  std::string sentence;              // the one line of the index
  std::vector<std::string> explain;  // paragraphs
  std::string look;                  // what to look at
  std::string try_this;              // one thing to try
  std::string cite;                  // e.g. "[SJ08] §3.2.1.1" (keys of docs/references.md)
};

struct Stop {
  std::string name;
  StopText text;
  HexMesh mesh;
  // Computed from the stop's own analysis (sheet ids are only known after it).
  std::function<Highlight(const Analysis&)> highlight;
};

// The stops in tour order.
const std::vector<std::string>& stop_names();
// Builds one stop; throws UsageError (a std::invalid_argument) naming the known stops for an
// unknown name.
Stop make_stop(std::string_view name);

}  // namespace hexproof::tour
