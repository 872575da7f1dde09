// What the tour writes besides the explorer itself: the `tour` object a stop's page carries in
// its data (text, highlight, links), and the index page with one thumbnail per stop.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/analysis/analysis.h"
#include "reference/io/xml_escape.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "tour/tour_stop.h"

namespace hexproof::tour {

// The page of stop `k` of `names` is `<name>.html`; the object links the previous and next
// stops (null at the ends) and index.html.
// `surfaces` is fine_sheet_surfaces of the highlight's fine sheets.
nlohmann::json stop_json(const Stop& stop, const Highlight& highlight, const std::vector<std::string>& names,
                         std::size_t k, nlohmann::json surfaces = nlohmann::json::array());

// The dual surfaces of fine sheets: [{"sheet": id, "quads": [x, y, z, ... 12 per quad]}], one
// quad per hex crossing, through the midpoints of the hex's 4 edges along the crossing axis.
nlohmann::json fine_sheet_surfaces(const Analysis& an, const std::vector<std::uint32_t>& fine_sheets);

// A small picture of the mesh without a browser: its boundary quads seen from a fixed
// axonometric direction, back to front, lit quads (flags per hex) in the highlight colour.
std::string thumbnail_svg(const HexMesh& mesh, const Topology& topo, const std::vector<std::uint8_t>& lit_hexes);

struct IndexEntry {
  std::string name, title, sentence, cite, thumbnail_svg;
};
// index.html: self-contained, no script, one row per stop linking its page.
std::string index_html(const std::vector<IndexEntry>& entries);

// Text for HTML element content and attribute values (reference/io/xml_escape.h).
inline std::string html_escape(std::string_view text) { return io::xml_escape(text); }

}  // namespace hexproof::tour
