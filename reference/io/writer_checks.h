// What every writer checks before writing anything.
#pragma once

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// Throws UsageError when a coordinate is not finite (no reader of ours would take
// the file back), a hex references a missing vertex, or a field array's length is not
// components x (vertex or hex count).
void check_writable(const HexMesh& mesh, const MeshFields& fields);

// A field name safe for both writers: whitespace and control bytes become '_' (legacy VTK
// names cannot hold spaces), an empty name becomes "unnamed".
std::string field_name(const std::string& name);

}  // namespace hexproof::io
