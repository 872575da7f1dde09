// Reading a whole input file into memory, for every reader (meshes, surfaces).
#include "reference/io/file_bytes.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "reference/mesh/errors.h"

namespace hexproof::io {

// The whole file in a Buffer: no zero fill before the read overwrites it, and transparent huge
// pages for a large file (a 65 MB binary VTK took 0.72 s to read, most of it zeroing and faulting
// in 4 KiB pages, on a machine where page faults are dear).
detail::Buffer<char> read_file_bytes(const std::filesystem::path& path, std::string_view kind) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ParseError::in_file(name, "is a directory, not a " + std::string(kind) + " file");
  // Checked before open(): opening a FIFO with no writer blocks, and a device never ends.
  struct stat st {};
  if (::stat(name.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw ParseError::in_file(
        name, "is not a regular file (a device, FIFO or socket); hexproof reads " + std::string(kind) + " files");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(name.c_str(), "rb"), &std::fclose);
  if (!file) throw ParseError::in_file(name, std::string("cannot open: ") + std::strerror(errno));
  // One read of the whole file when its size is known (regular files), chunks otherwise.
  detail::Buffer<char> bytes;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), file.get()));
  }
  char buffer[1 << 16];
  while (!std::ferror(file.get())) {
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, file.get());
    bytes.insert(bytes.end(), buffer, buffer + got);
    if (got < sizeof buffer) break;
  }
  if (std::ferror(file.get())) throw ParseError::in_file(name, std::string("read error: ") + std::strerror(errno));
  return bytes;
}

}  // namespace hexproof::io
