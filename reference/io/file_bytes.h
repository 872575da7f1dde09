// A whole input file in memory, as every reader takes it.
#pragma once

#include <filesystem>
#include <string_view>

#include "reference/common/buffer.h"

namespace hexproof::io {

// The file's bytes. Throws ParseError naming the file when it is a directory, not a regular file
// (a FIFO with no writer would block, a device never ends), cannot be opened or fails to read;
// `kind` names what was expected ("mesh": "is a directory, not a mesh file").
detail::Buffer<char> read_file_bytes(const std::filesystem::path& path, std::string_view kind);

}  // namespace hexproof::io
