// read_mesh and read_mesh_bytes: load the file, undo gzip, pick the reader.
#include <algorithm>
#include <cstdio>

#include "reference/common/buffer.h"
#include "reference/io/file_bytes.h"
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

std::string_view skip_leading_space(std::string_view s) {
  std::size_t i = 0;
  // A UTF-8 byte order mark, then blanks.
  if (s.starts_with("\xEF\xBB\xBF")) i = 3;
  while (i < s.size() && io::is_separator(s[i])) ++i;
  return s.substr(i);
}

ReadResult read_mesh_file(const std::filesystem::path& path, const ReadOptions& options);

// How many decompressed bytes are looked at before the whole gzip file is inflated.
constexpr std::size_t kGzipHeadBytes = 4096;

// The offset of the first byte that no text file holds (a control byte but tab, carriage return,
// line feed and vertical and form feeds), or npos. Only the first line is looked at when `whole` is false (a
// binary legacy VTK file or a .vtu's appended data may follow a text header).
std::size_t first_binary_byte(std::string_view s, bool whole) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n' && !whole) break;
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t' && c != '\r' && c != '\n' && c != '\f' && c != '\v') return i;
  }
  return std::string_view::npos;
}

// Refuses gzip data whose first bytes cannot start a `format` file (zeros, random bytes, another
// format), so garbage costs one small inflate instead of decompressing up to the cap. A text
// format whose head is text but not its keyword (comments first, say) is left to its reader; a
// Medit file is text throughout, so one control byte in its head is enough to refuse it.
void check_gzip_head(std::string_view compressed, const std::string& name, MeshFormat format) {
  const std::string head = io::gunzip_head(compressed, name, kGzipHeadBytes);
  if (head.empty()) return;
  const std::optional<MeshFormat> sniffed = sniff_format(head);
  if (sniffed && sniffed != format) {
    throw ParseError::in_file(name, std::string("the decompressed data is a ") + format_name(*sniffed) +
                                        " file, not " + format_name(format) + " as the name says");
  }
  if (format == MeshFormat::kOvm) {
    if (sniffed) return;
    throw ParseError::in_file(name, "the decompressed data does not start like an OpenVolumeMesh file; not a gzipped mesh?");
  }
  const std::size_t bad = first_binary_byte(head, format == MeshFormat::kMedit);
  if (bad == std::string_view::npos) return;
  char code[8];
  std::snprintf(code, sizeof code, "0x%02x", static_cast<unsigned char>(head[bad]));
  throw ParseError::in_file(name, std::string("the decompressed data is not a ") + format_name(format) +
                                      " file: byte " + std::to_string(bad) + " of it is " + code +
                                      ", which no text line holds; not a gzipped mesh?");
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

std::uint64_t decompression_limit(const ReadOptions& options, std::uint64_t file_bytes) {
  if (options.max_inflation_ratio == 0) return options.max_decompressed_bytes;
  const std::uint64_t relative = file_bytes > options.max_decompressed_bytes / options.max_inflation_ratio
                                     ? options.max_decompressed_bytes
                                     : std::max(kInflationFloorBytes, file_bytes * options.max_inflation_ratio);
  return std::min(options.max_decompressed_bytes, relative);
}

ReadResult read_mesh_bytes(std::string_view bytes, const std::string& name, MeshFormat format,
                           const ReadOptions& caller_options) {
  ReadOptions options = caller_options;
  options.max_decompressed_bytes = decompression_limit(caller_options, bytes.size());
  options.max_inflation_ratio = 0;  // applied: the VTU reader's arrays share the same cap
  std::string inflated;
  const bool gzipped = io::is_gzip(bytes);
  if (gzipped) {
    check_gzip_head(bytes, name, format);
    inflated = io::gunzip(bytes, name, options.max_decompressed_bytes);
    bytes = inflated;
  }
  ReadResult result;
  switch (format) {
    case MeshFormat::kMedit:
      result = io::read_medit(bytes, name);
      break;
    case MeshFormat::kVtkLegacy:
      result = io::read_vtk_legacy(bytes, name, options.retype_hex);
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

namespace {

ReadResult read_mesh_file(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  std::optional<MeshFormat> format;
  std::optional<ParseError> unknown_extension;
  try {
    format = format_from_name(path);
  } catch (const ParseError& e) {
    unknown_extension = e;
  }
  const detail::Buffer<char> file = io::read_file_bytes(path, "mesh");
  const std::string_view bytes(file.data(), file.size());
  if (!format) {
    if (io::is_gzip(bytes)) {
      format = sniff_format(io::gunzip_head(bytes, name, kGzipHeadBytes));
      if (!format) throw *unknown_extension;
      check_gzip_head(bytes, name, *format);
      const std::string inflated = io::gunzip(bytes, name, decompression_limit(options, bytes.size()));
      ReadOptions applied = options;
      applied.max_decompressed_bytes = decompression_limit(options, bytes.size());
      applied.max_inflation_ratio = 0;
      ReadResult result = read_mesh_bytes(inflated, name, *format, applied);
      result.info.gzipped = true;
      return result;
    }
    format = sniff_format(bytes);
    if (!format) throw *unknown_extension;
  }
  return read_mesh_bytes(bytes, name, *format, options);
}

}  // namespace

ReadResult read_mesh(const std::filesystem::path& path, const ReadOptions& options) {
  try {
    return read_mesh_file(path, options);
  } catch (const std::bad_alloc&) {
    throw ParseError::in_file(path.string(), "out of memory while reading (the file or its decoded data is too large)");
  }
}

}  // namespace hexproof
