// read_mesh and read_mesh_bytes: load the file, undo gzip, pick the reader.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "reference/io/gzip.h"
#include "reference/io/line_reader.h"
#include "reference/io/medit_reader.h"
#include "reference/io/mesh_io.h"
#include "reference/io/ovm_reader.h"
#include "reference/io/vtk_legacy_reader.h"
#include "reference/io/vtu_reader.h"
#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

std::string read_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParseError::in_file(name, "is a directory, not a mesh file");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(name.c_str(), "rb"), &std::fclose);
  if (!file) throw ParseError::in_file(name, std::string("cannot open: ") + std::strerror(errno));
  // One read of the whole file when its size is known (regular files), chunks otherwise.
  std::string bytes;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), file.get()));
  }
  char buffer[1 << 16];
  while (!std::ferror(file.get())) {
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, file.get());
    bytes.append(buffer, got);
    if (got < sizeof buffer) break;
  }
  if (std::ferror(file.get())) throw ParseError::in_file(name, std::string("read error: ") + std::strerror(errno));
  return bytes;
}

std::string_view skip_leading_space(std::string_view s) {
  std::size_t i = 0;
  // A UTF-8 byte order mark, then blanks.
  if (s.starts_with("\xEF\xBB\xBF")) i = 3;
  while (i < s.size() && io::is_separator(s[i])) ++i;
  return s.substr(i);
}

}  // namespace

std::optional<MeshFormat> sniff_format(std::string_view bytes) {
  if (bytes.starts_with("OVMB")) return MeshFormat::kOvm;
  const std::string_view s = skip_leading_space(bytes);
  if (io::istarts_with(s, "MeshVersionFormatted")) return MeshFormat::kMedit;
  if (io::istarts_with(s, "# vtk DataFile")) return MeshFormat::kVtkLegacy;
  if (s.starts_with("<?xml") || s.starts_with("<VTKFile")) return MeshFormat::kVtu;
  if (io::istarts_with(s, "OVM ASCII")) return MeshFormat::kOvm;
  return std::nullopt;
}

ReadResult read_mesh_bytes(std::string_view bytes, const std::string& name, MeshFormat format,
                           const ReadOptions& options) {
  std::string inflated;
  const bool gzipped = io::is_gzip(bytes);
  if (gzipped) {
    inflated = io::gunzip(bytes, name, options.max_decompressed_bytes);
    bytes = inflated;
  }
  ReadResult result;
  switch (format) {
    case MeshFormat::kMedit:
      result = io::read_medit(bytes, name);
      break;
    case MeshFormat::kVtkLegacy:
      result = io::read_vtk_legacy(bytes, name);
      break;
    case MeshFormat::kVtu:
      result = io::read_vtu(bytes, name, options);
      break;
    case MeshFormat::kOvm:
      result = io::read_ovm(bytes, name);
      break;
  }
  result.info.format = format;
  result.info.gzipped = gzipped;
  return result;
}

ReadResult read_mesh(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  std::optional<MeshFormat> format;
  std::optional<ParseError> unknown_extension;
  try {
    format = format_from_name(path);
  } catch (const ParseError& e) {
    unknown_extension = e;
  }
  const std::string bytes = read_file(path);
  if (!format) {
    if (io::is_gzip(bytes)) {
      const std::string inflated = io::gunzip(bytes, name, options.max_decompressed_bytes);
      format = sniff_format(inflated);
      if (!format) throw *unknown_extension;
      ReadResult result = read_mesh_bytes(inflated, name, *format, options);
      result.info.gzipped = true;
      return result;
    }
    format = sniff_format(bytes);
    if (!format) throw *unknown_extension;
  }
  return read_mesh_bytes(bytes, name, *format, options);
}

}  // namespace hexproof
