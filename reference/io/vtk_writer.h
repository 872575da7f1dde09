// Legacy VTK .vtk BINARY writer.
#pragma once

#include <string>

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// "# vtk DataFile Version 4.2", BINARY (big-endian), POINTS double, CELLS / CELL_TYPES (type
// 12) with int32 entries, then POINT_DATA and CELL_DATA each holding one FIELD with the
// MeshFields arrays: DataArray as double, IntArray as int (int32) when every value fits, else
// long (64-bit). Every binary block ends with '\n'. Throws UsageError as
// check_writable does, and when a vertex id does not fit in int32.
std::string write_vtk_legacy(const HexMesh& mesh, const MeshFields& fields);

}  // namespace hexproof::io
