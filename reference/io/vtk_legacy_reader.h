// Legacy VTK .vtk reader (ASCII and BINARY, versions 1.0 to 5.1, UNSTRUCTURED_GRID). See
// docs/formats.md for what it accepts and refuses.
#pragma once

#include <string>
#include <string_view>

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// Reads the bytes of a legacy VTK file. Throws ParseError naming `path` and the line (ASCII)
// or byte offset (BINARY). With `retype_hex`, a cell of 8 point ids declared with another type
// (tetra, say) is read as a hexahedron and counted in info.retyped_hexes.
ReadResult read_vtk_legacy(std::string_view bytes, const std::string& path, bool retype_hex = false);

}  // namespace hexproof::io
