// VTK XML .vtu writer.
#pragma once

#include <string>

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// VTKFile UnstructuredGrid version 1.0, little-endian, header_type UInt64, every DataArray
// inline base64 (format="binary"), uncompressed, header and data in one base64 stream: Points
// Float64, connectivity and offsets Int64, types UInt8, MeshFields as Float64 / Int64 arrays in
// PointData and CellData. Throws UsageError as check_writable does.
std::string write_vtu(const HexMesh& mesh, const MeshFields& fields);

}  // namespace hexproof::io
