// OpenVolumeMesh ASCII (.ovm) reader: rebuilds each hexahedral polyhedron's 8 vertices in the
// numbering of reference_cell.h from its half-faces. See docs/formats.md.
#pragma once

#include <string>
#include <string_view>

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// Reads the text of an .ovm file. Binary OpenVolumeMesh (.ovmb, "OVMB" magic) is refused.
// Throws ParseError naming `path` and the line.
ReadResult read_ovm(std::string_view text, const std::string& path);

}  // namespace hexproof::io
