#include "reference/io/vtu_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <vector>

#include "reference/io/base64.h"
#include "reference/io/binary_values.h"
#include "reference/io/gzip.h"
#include "reference/io/line_reader.h"
#include "reference/io/vtk_cell_types.h"
#include "reference/io/xml_scanner.h"
#include "reference/mesh/errors.h"

namespace hexproof::io {
namespace {

// A binary value as a user would write it (%.17g keeps integers exact up to 2^53).
std::string entry_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

enum class ArrayFormat { kAscii, kBinary, kAppended };

struct ArrayRef {
  std::string name;
  ScalarType type = ScalarType::kFloat32;
  std::uint64_t components = 1;
  ArrayFormat format = ArrayFormat::kAscii;
  std::uint64_t offset = 0;              // appended: offset into the appended data
  std::vector<std::string_view> pieces;  // inline: the text directly inside the element
  std::size_t tag_offset = 0;
  bool present = false;
};

struct File {
  std::string_view bytes;
  std::string path;
  const ReadOptions* options = nullptr;
  bool big_endian = false;
  std::size_t header_size = 4;
  bool compressed = false;
  bool appended_raw = false;
  std::size_t appended_start = std::string_view::npos;  // just past the '_'
  std::size_t appended_end = 0;

  std::uint64_t line(std::size_t offset) const { return line_of_offset(bytes, offset); }
  [[noreturn]] void fail_array(const ArrayRef& a, const std::string& message) const {
    throw ParseError::at_line(path, line(a.tag_offset), "DataArray '" + a.name + "': " + message);
  }
  [[noreturn]] void fail_byte(std::size_t offset, const ArrayRef& a, const std::string& message) const {
    throw ParseError::at_byte(path, offset, "DataArray '" + a.name + "': " + message);
  }
};

// Raw bytes after the '_' of raw appended data, or decoded base64 (inline or appended).
class ByteSource {
 public:
  ByteSource(std::string_view raw, std::size_t file_offset) : raw_(raw), base_(file_offset), is_raw_(true), b64_({}) {}
  ByteSource(std::string_view base64, std::size_t file_offset, bool)
      : base_(file_offset), is_raw_(false), b64_(base64) {}

  std::size_t max_left() const { return is_raw_ ? raw_.size() - pos_ : b64_.max_bytes_left(); }
  std::size_t file_offset() const { return base_ + (is_raw_ ? pos_ : b64_.position()); }

  bool read(std::size_t n, std::string& out) {
    if (is_raw_) {
      if (n > raw_.size() - pos_) return false;
      out.append(raw_.substr(pos_, n));
      pos_ += n;
      return true;
    }
    return b64_.read(n, out);
  }
  std::size_t error_offset() const { return is_raw_ ? base_ + raw_.size() : base_ + b64_.error_offset(); }

 private:
  std::string_view raw_;
  std::size_t base_;
  std::size_t pos_ = 0;
  bool is_raw_;
  Base64Reader b64_;
};

std::uint64_t read_header_value(const File& f, const ArrayRef& a, ByteSource& src) {
  std::string h;
  const std::size_t at = src.file_offset();
  if (!src.read(f.header_size, h)) f.fail_byte(src.error_offset(), a, "truncated or invalid binary header");
  (void)at;
  return load_uint(reinterpret_cast<const unsigned char*>(h.data()), f.header_size, f.big_endian);
}

// Runs of whole binary values: run(bytes, first, n) gets the raw bytes of values first ..
// first + n - 1.
using ValueRun = std::function<void(const unsigned char* bytes, std::uint64_t first, std::uint64_t n)>;

// Cuts a stream of byte pieces (inflated blocks, base64 decoded in pieces) into whole values;
// a value split between two pieces is put together in a small carry buffer.
class ValueSplitter {
 public:
  ValueSplitter(std::size_t value_size, const ValueRun& run) : size_(value_size), run_(run) {}

  void push(std::string_view piece) {
    const auto* p = reinterpret_cast<const unsigned char*>(piece.data());
    std::size_t n = piece.size();
    if (carried_ > 0) {
      const std::size_t take = std::min(n, size_ - carried_);
      std::memcpy(carry_.data() + carried_, p, take);
      carried_ += take;
      p += take;
      n -= take;
      if (carried_ < size_) return;
      run_(carry_.data(), next_, 1);
      ++next_;
      carried_ = 0;
    }
    const std::size_t whole = n / size_;
    if (whole > 0) run_(p, next_, whole);
    next_ += whole;
    carried_ = n - whole * size_;
    std::memcpy(carry_.data(), p + whole * size_, carried_);
  }

 private:
  std::size_t size_;
  const ValueRun& run_;
  std::array<unsigned char, 8> carry_{};
  std::size_t carried_ = 0;
  std::uint64_t next_ = 0;
};

// Decoded bytes are handed on in pieces of this size, not gathered into one buffer beside the
// caller's array.
constexpr std::size_t kPieceBytes = std::size_t{1} << 20;

// The source of an array's binary data: inline base64 or appended (raw or base64) data.
ByteSource binary_source(const File& f, const ArrayRef& a, std::string& joined) {
  if (a.format == ArrayFormat::kBinary) {
    std::size_t non_blank = 0;
    std::string_view only;
    for (auto p : a.pieces) {
      if (p.find_first_not_of(" \t\r\n") != std::string_view::npos) {
        ++non_blank;
        only = p;
      }
    }
    if (non_blank > 1) {
      for (auto p : a.pieces) joined.append(p);
      only = joined;
    }
    const std::size_t file_offset =
        only.empty() || non_blank > 1 ? a.tag_offset : static_cast<std::size_t>(only.data() - f.bytes.data());
    return ByteSource(only, file_offset, true);
  }
  if (f.appended_start == std::string_view::npos)
    f.fail_array(a, "format=\"appended\" but the file has no AppendedData");
  const std::size_t size = f.appended_end - f.appended_start;
  if (a.offset > size) {
    f.fail_array(
        a, "offset " + std::to_string(a.offset) + " is beyond the " + std::to_string(size) + " bytes of AppendedData");
  }
  const std::string_view data = f.bytes.substr(f.appended_start + a.offset, size - a.offset);
  if (f.appended_raw) return ByteSource(data, f.appended_start + a.offset);
  return ByteSource(data, f.appended_start + a.offset, true);
}

// Uncompressed data: its size header, then the bytes in pieces.
void uncompressed_pieces(const File& f, const ArrayRef& a, ByteSource& src, std::uint64_t expected_bytes,
                         const std::function<void()>& prepare, ValueSplitter& out) {
  const std::uint64_t n = read_header_value(f, a, src);
  if (n != expected_bytes) {
    f.fail_array(a, "holds " + std::to_string(n) + " bytes, expected " + std::to_string(expected_bytes));
  }
  if (n > src.max_left()) {
    f.fail_byte(src.file_offset(), a,
                "declares " + std::to_string(n) + " bytes but at most " + std::to_string(src.max_left()) + " are left");
  }
  prepare();
  std::string piece;
  for (std::uint64_t left = n; left > 0;) {
    const std::size_t take = static_cast<std::size_t>(std::min<std::uint64_t>(left, kPieceBytes));
    piece.clear();
    if (!src.read(take, piece)) f.fail_byte(src.error_offset(), a, "truncated or invalid data");
    out.push(piece);
    left -= take;
  }
}

// vtkZLibDataCompressor data: [blocks, block size, last block size, compressed sizes...], then
// the blocks, each inflated in pieces. Every size is checked before anything is allocated.
void compressed_pieces(const File& f, const ArrayRef& a, ByteSource& src, std::uint64_t expected_bytes,
                       const std::function<void()>& prepare, ValueSplitter& out) {
  const std::uint64_t blocks = read_header_value(f, a, src);
  const std::uint64_t block_size = read_header_value(f, a, src);
  const std::uint64_t last_size = read_header_value(f, a, src);
  if (blocks > src.max_left() / f.header_size) {
    f.fail_byte(src.file_offset(), a,
                "compressed header declares " + std::to_string(blocks) + " blocks, more than the data left can hold");
  }
  const std::uint64_t limit = f.options->max_decompressed_bytes;
  std::uint64_t total = 0;
  if (blocks > 0) {
    const std::uint64_t last = last_size != 0 ? last_size : block_size;
    if (block_size > limit || last > block_size ||
        (blocks - 1 > 0 && block_size > 0 && blocks - 1 > (limit - last) / block_size)) {
      f.fail_array(a, "compressed blocks declare more than the decompression limit of " + std::to_string(limit) +
                          " bytes (or are inconsistent)");
    }
    total = (blocks - 1) * block_size + last;
  }
  if (total != expected_bytes) {
    f.fail_array(a, "holds " + std::to_string(total) + " bytes, expected " + std::to_string(expected_bytes));
  }
  std::vector<std::uint64_t> compressed_sizes(static_cast<std::size_t>(blocks));
  for (auto& c : compressed_sizes) c = read_header_value(f, a, src);
  const auto block_bytes = [&](std::uint64_t b) {
    return (b + 1 == blocks && last_size != 0) ? last_size : block_size;
  };
  // Every block against the data left and zlib's ratio before the caller allocates.
  std::uint64_t compressed_total = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = compressed_sizes[b];
    compressed_total += std::min<std::uint64_t>(csize, std::uint64_t{1} << 62);
    if (compressed_total > src.max_left()) {
      f.fail_byte(src.file_offset(), a,
                  "compressed block " + std::to_string(b) + " of " + std::to_string(csize) + " bytes is truncated");
    }
    if (block_bytes(b) > max_inflated_size(csize)) {
      f.fail_array(a, "compressed block " + std::to_string(b) + " claims " + std::to_string(block_bytes(b)) +
                          " bytes from " + std::to_string(csize) + ", more than zlib can produce");
    }
  }
  prepare();
  std::string block;
  const std::function<void(std::string_view)> sink = [&](std::string_view piece) { out.push(piece); };
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::size_t at = src.file_offset();
    block.clear();
    if (!src.read(static_cast<std::size_t>(compressed_sizes[b]), block)) {
      f.fail_byte(src.error_offset(), a, "truncated or invalid compressed data");
    }
    if (!zlib_inflate_to(block, block_bytes(b), sink)) {
      f.fail_byte(at, a,
                  "compressed block " + std::to_string(b) + " is corrupt or not " + std::to_string(block_bytes(b)) +
                      " bytes long");
    }
  }
}

// The `count` binary values of array `a`, handed to `run` piece by piece, decompressing zlib
// blocks if the file says so. prepare() is called once every declared size has been checked
// against the data and the decompression limit, before the first value: the caller allocates
// its array then, and the raw bytes never exist whole beside it.
void binary_values(const File& f, const ArrayRef& a, std::uint64_t count, const std::function<void()>& prepare,
                   const ValueRun& run) {
  const std::size_t size = scalar_size(a.type);
  if (f.compressed && count > f.options->max_decompressed_bytes / size) {
    f.fail_array(a, std::to_string(count) + " values exceed the decompression limit of " +
                        std::to_string(f.options->max_decompressed_bytes) +
                        " bytes (the larger of 128 MiB and 100 times the file's size, at most 2 GiB)");
  }
  std::string joined;
  ByteSource src = binary_source(f, a, joined);
  ValueSplitter out(size, run);
  if (f.compressed) {
    compressed_pieces(f, a, src, count * size, prepare, out);
  } else {
    uncompressed_pieces(f, a, src, count * size, prepare, out);
  }
}

// Calls visit(i, token) for the `count` whitespace-separated values of an ascii array;
// more or fewer values is an error.
template <class Prepare, class Visit>
void visit_ascii(const File& f, const ArrayRef& a, std::uint64_t count, Prepare prepare, Visit visit) {
  std::uint64_t text_bytes = 0;
  for (auto p : a.pieces) text_bytes += p.size();
  if (count > (text_bytes + 1) / 2) {
    f.fail_array(
        a, "needs " + std::to_string(count) + " values but its text has only " + std::to_string(text_bytes) + " bytes");
  }
  prepare();
  std::uint64_t i = 0;
  // Line numbers are counted once over the whole array, not from the file start per piece.
  std::size_t counted_to = a.tag_offset;
  std::uint64_t line = f.line(a.tag_offset);
  for (auto p : a.pieces) {
    const std::size_t begin = static_cast<std::size_t>(p.data() - f.bytes.data());
    line += static_cast<std::uint64_t>(std::count(f.bytes.begin() + static_cast<std::ptrdiff_t>(counted_to),
                                                  f.bytes.begin() + static_cast<std::ptrdiff_t>(begin), '\n'));
    counted_to = begin;
    LineReader in(p, f.path);
    in.set_first_line(line);
    while (!in.at_end()) {
      const std::string_view token = in.next("value");
      if (i >= count)
        in.fail("DataArray '" + a.name + "' has more than the " + std::to_string(count) + " values expected");
      visit(i, token, in);
      ++i;
    }
  }
  if (i != count) {
    f.fail_array(a, "has " + std::to_string(i) + " values, expected " + std::to_string(count));
  }
}

// Calls prepare() once the array is known to hold `count` values (so the caller allocates only
// then), and visit(i, value) for each.
template <class Prepare, class Visit>
void visit_ints(const File& f, const ArrayRef& a, std::uint64_t count, Prepare prepare, Visit visit) {
  if (a.format == ArrayFormat::kAscii) {
    visit_ascii(f, a, count, prepare, [&](std::uint64_t i, std::string_view token, LineReader& in) {
      std::int64_t v = 0;
      if (!parse_int64(token, v)) {
        double d = 0;
        if (!is_floating(a.type) || parse_double(token, d) != DoubleParse::kOk || std::trunc(d) != d ||
            !(std::abs(d) < 9e15)) {
          in.fail("DataArray '" + a.name + "': expected an integer, found " + quoted(token));
        }
        v = static_cast<std::int64_t>(d);
      }
      visit(i, v);
    });
    return;
  }
  const std::size_t size = scalar_size(a.type);
  binary_values(f, a, count, prepare, [&](const unsigned char* p, std::uint64_t first, std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k, p += size) {
      std::int64_t v = 0;
      if (!load_as_int(p, a.type, f.big_endian, v)) {
        f.fail_array(a, "entry " + std::to_string(first + k) + " = " +
                            entry_text(load_as_double(p, a.type, f.big_endian)) + " is not an integer in range");
      }
      visit(first + k, v);
    }
  });
}

// Calls prepare() once the array is known to hold `count` values (so the caller allocates only
// then), and visit(i, value) for each.
template <class Prepare, class Visit>
void visit_doubles(const File& f, const ArrayRef& a, std::uint64_t count, Prepare prepare, Visit visit) {
  if (a.format == ArrayFormat::kAscii) {
    visit_ascii(f, a, count, prepare, [&](std::uint64_t i, std::string_view token, LineReader& in) {
      double d = 0;
      const DoubleParse parsed = parse_double(token, d);
      if (parsed == DoubleParse::kOutOfRange) {
        in.fail("DataArray '" + a.name + "': value " + quoted(token) + " is out of the range of a double");
      }
      if (parsed != DoubleParse::kOk) {
        in.fail("DataArray '" + a.name + "': expected a number, found " + quoted(token));
      }
      if (!std::isfinite(d)) {
        in.fail("DataArray '" + a.name + "': value " + quoted(token) +
                " is not finite; NaN and infinite coordinates are refused");
      }
      visit(i, d);
    });
    return;
  }
  const std::size_t size = scalar_size(a.type);
  binary_values(f, a, count, prepare, [&](const unsigned char* p, std::uint64_t first, std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k, p += size) {
      const double d = load_as_double(p, a.type, f.big_endian);
      if (!std::isfinite(d)) {
        f.fail_array(a,
                     "value " + std::to_string(first + k) + " is not finite; NaN and infinite coordinates are refused");
      }
      visit(first + k, d);
    }
  });
}

std::uint64_t count_attribute(const XmlScanner& xml, const XmlTag& tag, std::string_view name, std::uint64_t max) {
  const auto value = tag.attribute(name);
  if (!value) xml.fail(tag.begin, "<" + std::string(tag.name) + "> has no " + std::string(name) + " attribute");
  std::int64_t v = 0;
  if (!parse_int64(*value, v) || v < 0) {
    xml.fail(tag.begin, std::string(name) + "=" + quoted(*value) + " is not a non-negative integer");
  }
  if (static_cast<std::uint64_t>(v) > max) {
    xml.fail(tag.begin, std::string(name) + "=" + std::to_string(v) + " exceeds the limit of " + std::to_string(max));
  }
  return static_cast<std::uint64_t>(v);
}

ArrayRef parse_array_tag(const XmlScanner& xml, const XmlTag& tag) {
  ArrayRef a;
  a.present = true;
  a.tag_offset = tag.begin;
  a.name = std::string(tag.attribute("Name").value_or(""));
  const auto type = tag.attribute("type");
  if (!type) xml.fail(tag.begin, "DataArray '" + a.name + "' has no type attribute");
  const auto scalar = vtu_scalar_type(*type);
  if (!scalar) xml.fail(tag.begin, "DataArray '" + a.name + "' has unsupported type " + quoted(*type));
  a.type = *scalar;
  if (tag.attribute("NumberOfComponents")) a.components = count_attribute(xml, tag, "NumberOfComponents", 1 << 20);
  const std::string_view format = tag.attribute("format").value_or("ascii");
  if (format == "ascii") {
    a.format = ArrayFormat::kAscii;
  } else if (format == "binary") {
    a.format = ArrayFormat::kBinary;
  } else if (format == "appended") {
    a.format = ArrayFormat::kAppended;
    a.offset = count_attribute(xml, tag, "offset", std::uint64_t{1} << 62);
  } else {
    xml.fail(tag.begin, "DataArray '" + a.name + "' has unknown format " + quoted(format));
  }
  return a;
}

// After a <DataArray> start tag: collects the text directly inside it and skips child elements
// (InformationKey and the like) up to the matching </DataArray>.
void collect_array_text(XmlScanner& xml, const XmlTag& open, ArrayRef* array) {
  XmlTag tag;
  int depth = 0;
  while (true) {
    if (!xml.next(tag)) xml.fail(open.begin, "<DataArray> is not closed");
    if (depth == 0 && array != nullptr) {
      for (auto piece : xml.text_before()) {
        // Blank pieces (indentation around child elements) hold no values.
        if (piece.find_first_not_of(" \t\r\n") != std::string_view::npos) array->pieces.push_back(piece);
      }
    }
    if (tag.kind == XmlTag::Kind::kStart) {
      if (++depth > 64) xml.fail(tag.begin, "elements nested too deeply");
    } else if (tag.kind == XmlTag::Kind::kEnd) {
      if (depth == 0) {
        if (tag.name != "DataArray") xml.fail(tag.begin, "</" + std::string(tag.name) + "> closes <DataArray>");
        return;
      }
      --depth;
    }
  }
}

// The <VTKFile> element: the layout of every binary array (byte order, header size,
// compression). Returns the file's version attribute.
std::string read_root(XmlScanner& xml, File& f) {
  XmlTag tag;
  while (true) {
    if (!xml.next(tag)) throw ParseError::in_file(f.path, "not a VTK XML file: no <VTKFile> element");
    if (tag.kind != XmlTag::Kind::kEnd) break;
  }
  if (tag.name != "VTKFile")
    xml.fail(tag.begin, "not a VTK XML file: the root element is <" + std::string(tag.name) + ">");
  const std::string_view type = tag.attribute("type").value_or("");
  if (type != "UnstructuredGrid") {
    xml.fail(tag.begin, "VTKFile type " + quoted(type) + " is not supported (only UnstructuredGrid)");
  }
  const std::string_view order = tag.attribute("byte_order").value_or("LittleEndian");
  if (order == "BigEndian") {
    f.big_endian = true;
  } else if (order != "LittleEndian") {
    xml.fail(tag.begin, "unknown byte_order " + quoted(order));
  }
  const std::string_view header = tag.attribute("header_type").value_or("UInt32");
  if (header == "UInt64") {
    f.header_size = 8;
  } else if (header != "UInt32") {
    xml.fail(tag.begin, "unsupported header_type " + quoted(header) + " (UInt32 or UInt64)");
  }
  if (const auto compressor = tag.attribute("compressor")) {
    if (*compressor != "vtkZLibDataCompressor") {
      xml.fail(tag.begin, "compressor " + quoted(*compressor) + " is not supported (only vtkZLibDataCompressor)");
    }
    f.compressed = true;
  }
  if (tag.kind == XmlTag::Kind::kEmpty) xml.fail(tag.begin, "empty <VTKFile>");
  return std::string(tag.attribute("version").value_or("?"));
}

// What the scan of the elements below <VTKFile> finds: the one Piece's sizes and the arrays
// the mesh is made of (the others are only listed as skipped).
struct PieceArrays {
  int pieces = 0;
  std::uint64_t n_points = 0, n_cells = 0;
  std::size_t piece_offset = 0;
  ArrayRef points, connectivity, offsets, types;
  bool formats_seen[3] = {false, false, false};
  bool closed = false;
};

// <AppendedData>: where its bytes start and end, and their encoding.
void locate_appended_data(XmlScanner& xml, const XmlTag& tag, File& f) {
  const std::string_view bytes = f.bytes;
  const std::string_view encoding = tag.attribute("encoding").value_or("raw");
  if (encoding == "raw") {
    f.appended_raw = true;
  } else if (encoding != "base64") {
    xml.fail(tag.begin, "unknown AppendedData encoding " + quoted(encoding));
  }
  std::size_t i = tag.end;
  while (i < bytes.size() && is_separator(bytes[i])) ++i;
  if (tag.kind == XmlTag::Kind::kEmpty || i >= bytes.size() || bytes[i] != '_') {
    xml.fail(tag.begin, "AppendedData must start with '_'");
  }
  f.appended_start = i + 1;
  f.appended_end = bytes.size();
  if (!f.appended_raw) {
    // Base64 text ends at the closing tag.
    const std::size_t lt = bytes.find('<', f.appended_start);
    if (lt != std::string_view::npos) f.appended_end = lt;
  }
}

enum class Section { kOutside, kPoints, kCells, kData };

// The array a <DataArray> in `section` fills, or nullptr for one that is only listed.
ArrayRef* target_of(XmlScanner& xml, const XmlTag& tag, const ArrayRef& array, Section section, PieceArrays& p) {
  if (section == Section::kPoints) {
    if (p.points.present) xml.fail(tag.begin, "second DataArray in <Points>");
    return &p.points;
  }
  if (section != Section::kCells) return nullptr;
  if (array.name == "faces" || array.name == "faceoffsets") {
    xml.fail(tag.begin, "polyhedral cells (DataArray '" + array.name + "') are not supported");
  }
  ArrayRef* target = array.name == "connectivity" ? &p.connectivity
                     : array.name == "offsets"    ? &p.offsets
                     : array.name == "types"      ? &p.types
                                                  : nullptr;
  if (target != nullptr && target->present) xml.fail(tag.begin, "second DataArray '" + array.name + "' in <Cells>");
  return target;
}

// Walks the elements after <VTKFile> up to its end or to <AppendedData>, whose raw bytes may
// hold anything.
PieceArrays scan_piece(XmlScanner& xml, File& f, std::vector<std::string>& skipped) {
  PieceArrays p;
  Section section = Section::kOutside;
  std::vector<std::string_view> open{"VTKFile"};
  XmlTag tag;
  while (xml.next(tag)) {
    if (tag.kind == XmlTag::Kind::kEnd) {
      if (open.empty() || open.back() != tag.name) {
        xml.fail(tag.begin, "</" + std::string(tag.name) + "> does not close <" +
                                std::string(open.empty() ? std::string_view("nothing") : open.back()) + ">");
      }
      open.pop_back();
      if (open.empty()) p.closed = true;
      if (tag.name == "Points" || tag.name == "Cells" || tag.name == "PointData" || tag.name == "CellData" ||
          tag.name == "FieldData") {
        section = Section::kOutside;
      }
      if (open.empty()) break;
      continue;
    }
    const bool empty = tag.kind == XmlTag::Kind::kEmpty;
    if (tag.name == "AppendedData") {
      locate_appended_data(xml, tag, f);
      break;
    }
    if (tag.name == "Piece") {
      if (++p.pieces > 1) xml.fail(tag.begin, "more than one <Piece> is not supported");
      p.n_points = count_attribute(xml, tag, "NumberOfPoints", kMaxVertices);
      p.n_cells = count_attribute(xml, tag, "NumberOfCells", kMaxHexes);
      p.piece_offset = tag.begin;
    } else if (tag.name == "Points") {
      section = Section::kPoints;
    } else if (tag.name == "Cells") {
      section = Section::kCells;
    } else if (tag.name == "PointData" || tag.name == "CellData" || tag.name == "FieldData") {
      section = Section::kData;
    } else if (tag.name == "DataArray") {
      ArrayRef array = parse_array_tag(xml, tag);
      ArrayRef* target = target_of(xml, tag, array, section, p);
      if (target == nullptr && section != Section::kPoints && section != Section::kCells) {
        skipped.push_back(std::string(open.back()) + " array '" + array.name + "'");
      }
      if (target != nullptr) {
        p.formats_seen[static_cast<int>(array.format)] = true;
        *target = std::move(array);
      }
      if (!empty) collect_array_text(xml, tag, target);
      continue;
    }
    if (!empty) {
      if (open.size() > 64) xml.fail(tag.begin, "elements nested too deeply");
      open.push_back(tag.name);
    }
  }
  return p;
}

// The file ended, or reached its appended data, with everything the mesh needs.
void require_piece(const File& f, const PieceArrays& p) {
  if (!p.closed && f.appended_start == std::string_view::npos) {
    throw ParseError::at_byte(f.path, f.bytes.size(), "truncated file: <VTKFile> is not closed");
  }
  if (p.pieces == 0) throw ParseError::in_file(f.path, "no <Piece> element");
  const auto require = [&](const ArrayRef& a, const char* what) {
    if (!a.present) throw ParseError::at_line(f.path, f.line(p.piece_offset), std::string("no ") + what + " DataArray");
  };
  require(p.points, "Points");
  require(p.connectivity, "Cells connectivity");
  require(p.offsets, "Cells offsets");
  require(p.types, "Cells types");
  if (p.points.components != 3) {
    f.fail_array(p.points, "has " + std::to_string(p.points.components) + " components, expected 3");
  }
}

// The cells' sizes and types: every cell a hexahedron or a voxel of 8 point ids. Returns which
// cells are voxels. Sizes are read first, so that a cell of another type that carries 8 ids can
// be called what it likely is; types then, so that a non-hex cell is reported by its type
// rather than by its size.
std::vector<std::uint8_t> read_cell_types(const File& f, const PieceArrays& p) {
  const std::uint64_t n_cells = p.n_cells;
  std::vector<std::int64_t> ends;  // offsets[c]: one past the last id of cell c
  visit_ints(
      f, p.offsets, n_cells, [&] { ends.resize(n_cells); }, [&](std::uint64_t c, std::int64_t o) { ends[c] = o; });
  const auto begin_of = [&](std::uint64_t c) { return c == 0 ? std::int64_t{0} : ends[c - 1]; };
  // Cell c's id count; none when its offset is below the one before. The difference is taken
  // unsigned: two far-apart offsets overflow a signed one.
  const auto size_of = [&](std::uint64_t c) -> std::optional<std::uint64_t> {
    if (ends[c] < begin_of(c)) return std::nullopt;
    return static_cast<std::uint64_t>(ends[c]) - static_cast<std::uint64_t>(begin_of(c));
  };
  std::vector<std::uint8_t> is_voxel;
  visit_ints(
      f, p.types, n_cells, [&] { is_voxel.resize(n_cells); },
      [&](std::uint64_t c, std::int64_t t) {
        if (t != kVtkHexahedron && t != kVtkVoxel) {
          f.fail_array(p.types,
                       "cell " + std::to_string(c) + " has VTK type " + std::to_string(t) + " (" +
                           vtk_cell_type_name(t) + ")" +
                           (size_of(c) == 8 ? " but carries 8 point ids, likely a mislabelled hexahedron" : "") +
                           "; hexproof reads only hexahedra (12) and voxels (11)");
        }
        is_voxel[c] = t == kVtkVoxel;
      });
  for (std::uint64_t c = 0; c < n_cells; ++c) {
    const std::optional<std::uint64_t> size = size_of(c);
    if (size != 8) {
      const std::int64_t t = is_voxel[c] ? kVtkVoxel : kVtkHexahedron;
      const std::string cell =
          "cell " + std::to_string(c) + " (VTK type " + std::to_string(t) + ", " + vtk_cell_type_name(t) + ")";
      f.fail_array(p.offsets, size ? cell + " has " + std::to_string(*size) + " points (offset " +
                                         std::to_string(ends[c]) + "), expected 8"
                                   : cell + " has offset " + std::to_string(ends[c]) + ", below the offset " +
                                         std::to_string(begin_of(c)) + " before it");
    }
  }
  return is_voxel;
}

void read_connectivity(const File& f, const PieceArrays& p, const std::vector<std::uint8_t>& is_voxel, HexMesh& mesh) {
  static constexpr std::array<std::uint64_t, 8> kVoxelToHex = {0, 1, 3, 2, 4, 5, 7, 6};
  visit_ints(
      f, p.connectivity, 8 * p.n_cells, [&] { mesh.hex_vertices.resize(8 * p.n_cells); },
      [&](std::uint64_t i, std::int64_t v) {
        if (v < 0 || static_cast<std::uint64_t>(v) >= p.n_points) {
          f.fail_array(p.connectivity, "cell " + std::to_string(i / 8) + " references point " + std::to_string(v) +
                                           " but the Piece has " + std::to_string(p.n_points) + " points");
        }
        const std::uint64_t c = i / 8, k = i % 8;
        // Voxel corner k goes to hex corner kVoxelToHex[k] (the permutation is its own inverse).
        mesh.hex_vertices[8 * c + (is_voxel[c] ? kVoxelToHex[k] : k)] = static_cast<std::uint32_t>(v);
      });
}

// "vtu 1.0 appended-raw zlib UInt64", say: the version and how the arrays were stored.
std::string format_detail(const std::string& version, const File& f, const PieceArrays& p) {
  std::string detail = "vtu " + version;
  static constexpr const char* kFormatNames[] = {"ascii", "binary", "appended"};
  for (int k = 0; k < 3; ++k) {
    if (p.formats_seen[k]) detail += std::string(" ") + kFormatNames[k];
  }
  if (p.formats_seen[2]) detail += f.appended_raw ? "-raw" : "-base64";
  if (f.compressed) detail += " zlib";
  detail += f.header_size == 8 ? " UInt64" : " UInt32";
  return detail;
}

}  // namespace

ReadResult read_vtu(std::string_view bytes, const std::string& path, const ReadOptions& options) {
  File f;
  f.bytes = bytes;
  f.path = path;
  f.options = &options;
  XmlScanner xml(bytes, path);
  const std::string version = read_root(xml, f);
  ReadResult result;
  result.info.format = MeshFormat::kVtu;
  const PieceArrays p = scan_piece(xml, f, result.info.skipped);
  require_piece(f, p);
  HexMesh& mesh = result.mesh;
  visit_doubles(
      f, p.points, 3 * p.n_points, [&] { mesh.coords.resize(3 * p.n_points); },
      [&](std::uint64_t i, double d) { mesh.coords[i] = d; });
  const std::vector<std::uint8_t> is_voxel = read_cell_types(f, p);
  read_connectivity(f, p, is_voxel, mesh);
  result.info.format_detail = format_detail(version, f, p);
  return result;
}

}  // namespace hexproof::io
