// VTK XML UnstructuredGrid (.vtu) reader: ascii, inline base64 and appended (raw or base64)
// DataArrays, UInt32 or UInt64 headers, either byte order, optional zlib compression. See
// docs/formats.md for what it accepts and refuses.
#pragma once

#include <string>
#include <string_view>

#include "reference/io/mesh_io.h"

namespace hexproof::io {

// Reads the bytes of a .vtu file. Throws ParseError naming `path` and the line of the XML
// element (or the byte offset inside binary data).
ReadResult read_vtu(std::string_view bytes, const std::string& path, const ReadOptions& options);

}  // namespace hexproof::io
