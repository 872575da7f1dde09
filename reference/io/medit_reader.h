// Medit .mesh (ASCII) reader. See docs/formats.md for what it accepts and refuses.
#pragma once

#include <string>
#include <string_view>

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// Reads the text of a Medit ASCII file. Throws ParseError naming `path` and the line. The
// feature-tag sections (Edges, Ridges, Corners) are still listed as skipped, and their entries
// are carried in `mesh.feature_tags` (present when any of them has entries).
ReadResult read_medit(std::string_view text, const std::string& path);

}  // namespace hexproof::io
