#include "reference/io/vtk_legacy_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "reference/common/buffer.h"
#include "reference/io/binary_values.h"
#include "reference/io/line_reader.h"
#include "reference/io/vtk_cell_types.h"
#include "reference/mesh/errors.h"

namespace hexproof::io {
namespace {

// Reads `count` numbers of one array, ASCII tokens or big-endian binary values that start
// right after the keyword line. The size is checked against the bytes left before any value
// is read.
class ValueReader {
 public:
  ValueReader(LineReader& in, bool binary, ScalarType type, std::uint64_t count, const std::string& what)
      : in_(in), binary_(binary), type_(type), what_(what), left_(count) {
    if (binary_) {
      in_.skip_line();
      start_ = in_.offset();
      const std::size_t size = scalar_size(type);
      if (count > in_.bytes_left() / size) {
        in_.fail_at_byte(start_, what + ": " + std::to_string(count) + " values of " + std::to_string(size) +
                                     " bytes do not fit in the " + std::to_string(in_.bytes_left()) +
                                     " bytes left in the file");
      }
      end_ = start_ + count * size;
      pos_ = start_;
    } else if (count > (in_.bytes_left() + 1) / 2) {
      in_.fail(what + ": " + std::to_string(count) + " values do not fit in the " + std::to_string(in_.bytes_left()) +
               " bytes left in the file");
    }
  }

  std::int64_t next_int() {
    take();
    if (!binary_) return in_.read_int(what_);
    std::int64_t v = 0;
    if (!load_as_int(bytes_at(pos_), type_, true, v))
      in_.fail_at_byte(pos_, what_ + ": value is not an integer in range");
    last_ = pos_;
    pos_ += scalar_size(type_);
    return v;
  }

  double next_double() {
    take();
    if (!binary_) return in_.read_double(what_);
    const double v = load_as_double(bytes_at(pos_), type_, true);
    if (!std::isfinite(v)) {
      in_.fail_at_byte(pos_, what_ + " is not finite; NaN and infinite coordinates are refused");
    }
    last_ = pos_;
    pos_ += scalar_size(type_);
    return v;
  }

  // Position of the value just read: a token offset (ASCII) or a byte offset (binary).
  std::size_t position() const { return binary_ ? last_ : in_.token_offset(); }

  void finish() {
    if (binary_) in_.seek(end_);
  }

 private:
  // Never read past the declared count, whatever the caller's arithmetic.
  void take() {
    if (left_ == 0) in_.fail(what_ + ": more values needed than the section declares");
    --left_;
  }

  const unsigned char* bytes_at(std::size_t pos) const {
    return reinterpret_cast<const unsigned char*>(in_.text().data()) + pos;
  }

  LineReader& in_;
  bool binary_;
  ScalarType type_;
  std::string what_;
  std::uint64_t left_;
  std::size_t start_ = 0, end_ = 0, pos_ = 0, last_ = 0;
};

ScalarType read_type(LineReader& in, const std::string& what) {
  const std::string_view token = in.next(what + " data type");
  const auto type = legacy_scalar_type(token);
  if (!type) in.fail("unsupported data type " + quoted(token) + " for " + what);
  return *type;
}

std::uint64_t read_nonnegative(LineReader& in, const std::string& what, std::uint64_t max) {
  const std::int64_t v = in.read_int(what);
  if (v < 0) in.fail("negative " + what + " " + std::to_string(v));
  if (static_cast<std::uint64_t>(v) > max) {
    in.fail(what + " " + std::to_string(v) + " exceeds the limit of " + std::to_string(max));
  }
  return static_cast<std::uint64_t>(v);
}

// METADATA blocks (VTK 8+) run to the next empty line.
void skip_metadata(LineReader& in) {
  in.skip_line();
  while (in.bytes_left() > 0) {
    const std::string_view line = in.rest_of_line();
    if (line.find_first_not_of(" \t\r\v\f") == std::string_view::npos) break;
  }
}

// FIELD name n, then n arrays "name components tuples type" with their values.
void skip_field(LineReader& in, bool binary, std::vector<std::string>& skipped) {
  const std::string_view name = in.next("FIELD name");
  const std::string field_name(name);
  const std::uint64_t arrays = read_nonnegative(in, "FIELD array count", (in.bytes_left() + 1) / 8);
  for (std::uint64_t a = 0; a < arrays; ++a) {
    std::string_view array = in.next("FIELD array name");
    if (array == "METADATA") {
      skip_metadata(in);
      array = in.next("FIELD array name");
    }
    if (array == "NULL_ARRAY") continue;
    const std::uint64_t components = read_nonnegative(in, "FIELD array component count", 1 << 20);
    const std::uint64_t tuples = read_nonnegative(in, "FIELD array tuple count", std::uint64_t{1} << 40);
    const std::uint64_t values = components * tuples;
    const std::string_view type_name = in.next("FIELD array data type");
    if (iequals(type_name, "bit")) {
      if (binary) {
        in.skip_line();
        const std::uint64_t bytes = (values + 7) / 8;
        if (bytes > in.bytes_left()) in.fail("FIELD array " + quoted(array) + " is truncated");
        in.seek(in.offset() + bytes);
      } else {
        ValueReader values_in(in, false, ScalarType::kUInt8, values, "FIELD array value");
        for (std::uint64_t i = 0; i < values; ++i) values_in.next_int();
      }
      continue;
    }
    const auto type = legacy_scalar_type(type_name);
    if (!type) in.fail("FIELD array " + quoted(array) + " has unsupported data type " + quoted(type_name));
    ValueReader values_in(in, binary, *type, values, "FIELD array value");
    if (!binary) {
      for (std::uint64_t i = 0; i < values; ++i) in.next("FIELD array value");
    }
    values_in.finish();
  }
  skipped.push_back("FIELD " + field_name + " (" + std::to_string(arrays) + " arrays)");
}

// Buffers, not vectors: on a million-hex file these hold 80 MB only until the hexes are copied
// out, and huge pages make their first touch far cheaper (read was a third of a 1M-hex grid's
// page faults).
struct Cells {
  std::size_t offset = 0;                // of the CELLS keyword
  detail::Buffer<std::int64_t> offsets;  // cell i is connectivity[offsets[i], offsets[i+1])
  detail::Buffer<std::int64_t> connectivity;
  detail::Buffer<std::size_t> where;  // per cell, position of its record for messages
};

// "CELLS n size": n records "k id_1 ... id_k", size integers in all.
void read_cells_legacy(LineReader& in, bool binary, std::uint64_t n, std::uint64_t size, Cells& cells) {
  if (n > size) in.fail("CELLS declares " + std::to_string(n) + " cells in only " + std::to_string(size) + " integers");
  ValueReader values(in, binary, ScalarType::kInt32, size, "CELLS entry");
  cells.offsets.reserve(n + 1);
  cells.where.reserve(n);
  cells.connectivity.reserve(size - n);
  cells.offsets.push_back(0);
  std::uint64_t used = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (used == size) {
      in.fail_at_offset(cells.offset, "CELLS declares " + std::to_string(n) + " cells but its " + std::to_string(size) +
                                          " integers end after cell " + std::to_string(i - 1));
    }
    const std::int64_t k = values.next_int();
    cells.where.push_back(values.position());
    ++used;
    if (k < 0 || static_cast<std::uint64_t>(k) > size - used) {
      in.fail_at_offset(values.position(), "cell " + std::to_string(i) + " claims " + std::to_string(k) +
                                               " points, more than the CELLS size leaves");
    }
    for (std::int64_t j = 0; j < k; ++j) cells.connectivity.push_back(values.next_int());
    used += static_cast<std::uint64_t>(k);
    cells.offsets.push_back(static_cast<std::int64_t>(cells.connectivity.size()));
  }
  if (used != size) {
    in.fail_at_offset(cells.offset, "CELLS declares " + std::to_string(size) + " integers but its " +
                                        std::to_string(n) + " cells hold " + std::to_string(used));
  }
  values.finish();
}

// Version 5.1: "CELLS n_offsets n_connectivity", then OFFSETS and CONNECTIVITY arrays.
void read_cells_offsets(LineReader& in, bool binary, std::uint64_t n_offsets, std::uint64_t n_connectivity,
                        Cells& cells) {
  const std::string_view offsets_kw = in.next("OFFSETS");
  if (!iequals(offsets_kw, "OFFSETS")) in.fail("expected OFFSETS after CELLS, found " + quoted(offsets_kw));
  const ScalarType offsets_type = read_type(in, "OFFSETS");
  {
    ValueReader values(in, binary, offsets_type, n_offsets, "OFFSETS entry");
    cells.offsets.reserve(n_offsets);
    cells.where.reserve(n_offsets);
    for (std::uint64_t i = 0; i < n_offsets; ++i) {
      const std::int64_t o = values.next_int();
      const std::int64_t previous = i == 0 ? 0 : cells.offsets.back();
      if ((i == 0 && o != 0) || o < previous || static_cast<std::uint64_t>(o) > n_connectivity) {
        in.fail_at_offset(values.position(), "OFFSETS entry " + std::to_string(i) + " is " + std::to_string(o) +
                                                 (i == 0 ? ", expected 0"
                                                         : ", expected a value from " + std::to_string(previous) +
                                                               " to " + std::to_string(n_connectivity)));
      }
      cells.offsets.push_back(o);
      cells.where.push_back(values.position());
    }
    values.finish();
  }
  if (n_offsets == 0) cells.offsets.push_back(0);
  if (static_cast<std::uint64_t>(cells.offsets.back()) != n_connectivity) {
    in.fail_at_offset(cells.offset, "the last OFFSETS entry is " + std::to_string(cells.offsets.back()) +
                                        " but CELLS declares " + std::to_string(n_connectivity) +
                                        " connectivity entries");
  }
  if (!cells.where.empty()) cells.where.pop_back();  // n_offsets - 1 cells
  const std::string_view connectivity_kw = in.next("CONNECTIVITY");
  if (!iequals(connectivity_kw, "CONNECTIVITY")) {
    in.fail("expected CONNECTIVITY after OFFSETS, found " + quoted(connectivity_kw));
  }
  const ScalarType connectivity_type = read_type(in, "CONNECTIVITY");
  ValueReader values(in, binary, connectivity_type, n_connectivity, "CONNECTIVITY entry");
  cells.connectivity.reserve(n_connectivity);
  for (std::uint64_t i = 0; i < n_connectivity; ++i) cells.connectivity.push_back(values.next_int());
  values.finish();
}

// Keywords are letters and underscores; anything else is data.
bool looks_like_keyword(std::string_view token) {
  return std::all_of(token.begin(), token.end(),
                     [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; });
}

// One pass over a legacy VTK file: the header, then the sections of an UNSTRUCTURED_GRID up to
// the attributes, then the hexes assembled from CELLS and CELL_TYPES.
class LegacyVtkParser {
 public:
  LegacyVtkParser(std::string_view bytes, const std::string& path, bool retype_hex)
      : in_(bytes, path), retype_hex_(retype_hex) {
    result_.info.format = MeshFormat::kVtkLegacy;
  }

  ReadResult parse() {
    read_version_line();
    read_encoding_line();
    read_dataset_line();
    read_sections();
    build_hexes();
    result_.info.format_detail =
        "vtk-legacy " + std::to_string(major_) + "." + std::to_string(minor_) + (binary_ ? " binary" : " ascii");
    return std::move(result_);
  }

 private:
  // Line 1: "# vtk DataFile Version x.y".
  void read_version_line() {
    const std::string_view header = in_.rest_of_line();
    const auto words_end = [&](std::string_view s, std::size_t i) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      return i;
    };
    std::size_t i = words_end(header, 0);
    bool ok = i < header.size() && header[i] == '#';
    std::string_view version;
    if (ok) {
      i = words_end(header, i + 1);
      for (std::string_view word :
           {std::string_view("vtk"), std::string_view("DataFile"), std::string_view("Version")}) {
        if (!istarts_with(header.substr(i), word)) {
          ok = false;
          break;
        }
        i = words_end(header, i + word.size());
      }
      if (ok) {
        version = header.substr(i);
        while (!version.empty() && is_separator(version.back())) version.remove_suffix(1);
      }
    }
    if (!ok) {
      in_.fail_at_line(
          1, "not a legacy VTK file: the first line must start with '# vtk DataFile Version', found " + quoted(header));
    }
    {
      const std::size_t dot = version.find('.');
      std::int64_t a = 0, b = 0;
      if (dot == std::string_view::npos || !parse_int64(version.substr(0, dot), a) ||
          !parse_int64(version.substr(dot + 1), b) || a < 1 || a > 5 || b < 0 || b > 99) {
        in_.fail_at_line(1, "unsupported legacy VTK version " + quoted(version) + " (1.0 to 5.1 are read)");
      }
      major_ = static_cast<int>(a);
      minor_ = static_cast<int>(b);
    }
  }

  // Line 2 is the title; line 3 says ASCII or BINARY.
  void read_encoding_line() {
    in_.rest_of_line();  // line 2: the title
    std::string_view encoding = in_.rest_of_line();
    while (!encoding.empty() && is_separator(encoding.back())) encoding.remove_suffix(1);
    while (!encoding.empty() && is_separator(encoding.front())) encoding.remove_prefix(1);
    const std::uint64_t encoding_line = 3;
    if (iequals(encoding, "BINARY")) {
      binary_ = true;
    } else if (!iequals(encoding, "ASCII")) {
      in_.fail_at_line(encoding_line, "expected ASCII or BINARY on line 3, found " + quoted(encoding));
    }
    if (binary_) in_.use_byte_positions();
  }

  void read_dataset_line() {
    const std::string_view dataset = in_.next("DATASET");
    if (!iequals(dataset, "DATASET")) in_.fail("expected DATASET, found " + quoted(dataset));
    const std::string_view kind = in_.next("dataset type");
    if (!iequals(kind, "UNSTRUCTURED_GRID")) {
      in_.fail("DATASET " + std::string(quoted(kind)) + " is not supported (only UNSTRUCTURED_GRID)");
    }
  }

  // The sections up to the attributes (POINT_DATA / CELL_DATA), which are not needed.
  void read_sections() {
    while (!in_.at_end()) {
      const std::string_view keyword = in_.next("a keyword");
      if (iequals(keyword, "POINTS")) {
        read_points();
      } else if (iequals(keyword, "CELLS")) {
        read_cells();
      } else if (iequals(keyword, "CELL_TYPES")) {
        read_cell_types();
      } else if (iequals(keyword, "FIELD")) {
        skip_field(in_, binary_, result_.info.skipped);
      } else if (iequals(keyword, "METADATA")) {
        skip_metadata(in_);
      } else if (iequals(keyword, "POINT_DATA") || iequals(keyword, "CELL_DATA")) {
        skip_attributes(keyword);
        break;
      } else if (binary_ && !looks_like_keyword(keyword)) {
        // Data where a keyword should be: the section before held more values than it declared.
        in_.fail("binary data " + quoted(keyword.substr(0, 8)) + " where a keyword should follow " + previous_ +
                 ": does the count of " + previous_ + " match its data?");
      } else {
        in_.fail("unexpected keyword " + quoted(keyword) + " in an UNSTRUCTURED_GRID");
      }
    }
  }

  void read_points() {
    if (have_points_) in_.fail("second POINTS section");
    have_points_ = true;
    const std::uint64_t n = read_nonnegative(in_, "POINTS count", kMaxVertices);
    const ScalarType type = read_type(in_, "POINTS");
    ValueReader values(in_, binary_, type, 3 * n, "point coordinate");
    result_.mesh.coords.resize(3 * n);
    for (std::uint64_t k = 0; k < 3 * n; ++k) result_.mesh.coords[k] = values.next_double();
    values.finish();
    previous_ = "POINTS " + std::to_string(n);
  }

  void read_cells() {
    if (have_cells_) in_.fail("second CELLS section");
    have_cells_ = true;
    cells_.offset = in_.token_offset();
    const std::uint64_t a = read_nonnegative(in_, "CELLS count", std::uint64_t{1} << 40);
    const std::uint64_t b = read_nonnegative(in_, "CELLS size", std::uint64_t{1} << 40);
    // 5.x files put OFFSETS / CONNECTIVITY arrays after CELLS; accept either layout whatever
    // the version says, telling them apart by the keyword.
    std::size_t look = in_.offset();
    while (look < in_.text().size() && is_separator(in_.text()[look])) ++look;
    const bool offsets_layout = istarts_with(in_.text().substr(look), "OFFSETS");
    if (offsets_layout) {
      if (a > kMaxHexes + 1) in_.fail("CELLS declares " + std::to_string(a) + " offsets, more than hexproof's limit");
      read_cells_offsets(in_, binary_, a, b, cells_);
    } else {
      if (a > kMaxHexes) in_.fail("CELLS declares " + std::to_string(a) + " cells, more than hexproof's limit");
      read_cells_legacy(in_, binary_, a, b, cells_);
    }
    previous_ = "CELLS " + std::to_string(a) + " " + std::to_string(b);
  }

  void read_cell_types() {
    if (have_types_) in_.fail("second CELL_TYPES section");
    have_types_ = true;
    const std::uint64_t n = read_nonnegative(in_, "CELL_TYPES count", kMaxHexes);
    ValueReader values(in_, binary_, ScalarType::kInt32, n, "cell type");
    types_.resize(n);
    for (std::uint64_t c = 0; c < n; ++c) {
      std::int64_t t = values.next_int();
      if (t != kVtkHexahedron && t != kVtkVoxel) {
        // CELLS comes first in every writer's files: a cell of 8 ids typed otherwise is most
        // likely a hexahedron with a wrong type (some published files type them all as 10).
        const bool eight =
            have_cells_ && c + 1 < cells_.offsets.size() && cells_.offsets[c + 1] - cells_.offsets[c] == 8;
        if (eight && retype_hex_) {
          ++result_.info.retyped_hexes;
          t = kVtkHexahedron;
        } else {
          in_.fail_at_offset(values.position(),
                             "cell " + std::to_string(c) + " has VTK type " + std::to_string(t) + " (" +
                                 vtk_cell_type_name(t) + ")" +
                                 (eight ? " but carries 8 point ids, likely a mislabelled hexahedron; --retype-hex "
                                          "reads 8-point cells of any type as hexahedra"
                                        : "; hexproof reads only hexahedra (12) and voxels (11)"));
        }
      }
      types_[c] = static_cast<std::int32_t>(t);
    }
    values.finish();
    previous_ = "CELL_TYPES " + std::to_string(n);
  }

  void skip_attributes(std::string_view keyword) {
    // Attributes follow the geometry; nothing after them is needed.
    const std::string what(keyword);
    const std::int64_t n = in_.read_int(what + " count");
    if (!have_points_ || !have_cells_ || !have_types_) {
      in_.fail(what + " before the POINTS, CELLS and CELL_TYPES sections");
    }
    result_.info.skipped.push_back(what + " (" + std::to_string(n) + ") and what follows");
  }

  // Every section present and consistent; each cell 8 point ids naming points of the file.
  void build_hexes() {
    if (!have_points_) throw ParseError::in_file(in_.path(), "no POINTS section");
    if (!have_cells_) throw ParseError::in_file(in_.path(), "no CELLS section");
    if (!have_types_) throw ParseError::in_file(in_.path(), "no CELL_TYPES section");
    const std::uint64_t n_cells = cells_.offsets.size() - 1;
    if (n_cells != types_.size()) {
      in_.fail_at_offset(cells_.offset, "CELLS has " + std::to_string(n_cells) + " cells but CELL_TYPES has " +
                                            std::to_string(types_.size()));
    }

    const std::uint64_t n_points = result_.mesh.vertex_count();
    result_.mesh.hex_vertices.resize(8 * n_cells);
    static constexpr std::array<int, 8> kVoxelToHex = {0, 1, 3, 2, 4, 5, 7, 6};
    for (std::uint64_t c = 0; c < n_cells; ++c) {
      const std::int64_t begin = cells_.offsets[c], size = cells_.offsets[c + 1] - begin;
      if (size != 8) {
        in_.fail_at_offset(cells_.where[c], "cell " + std::to_string(c) + " (VTK type " + std::to_string(types_[c]) +
                                                ", " + vtk_cell_type_name(types_[c]) + ") has " + std::to_string(size) +
                                                " points, expected 8");
      }
      for (int k = 0; k < 8; ++k) {
        const int source = types_[c] == kVtkVoxel ? kVoxelToHex[k] : k;
        const std::int64_t v = cells_.connectivity[static_cast<std::size_t>(begin + source)];
        if (v < 0 || static_cast<std::uint64_t>(v) >= n_points) {
          in_.fail_at_offset(cells_.where[c], "cell " + std::to_string(c) + " references point " + std::to_string(v) +
                                                  " but the file has " + std::to_string(n_points) + " points");
        }
        result_.mesh.hex_vertices[8 * c + static_cast<std::uint64_t>(k)] = static_cast<std::uint32_t>(v);
      }
    }
  }

  LineReader in_;
  bool retype_hex_;
  ReadResult result_;
  int major_ = 0, minor_ = 0;
  bool binary_ = false;
  bool have_points_ = false, have_cells_ = false, have_types_ = false;
  Cells cells_;
  detail::Buffer<std::int32_t> types_;
  std::string previous_ = "the header";  // the section read last, to explain a garbled keyword
};

}  // namespace

ReadResult read_vtk_legacy(std::string_view bytes, const std::string& path, bool retype_hex) {
  return LegacyVtkParser(bytes, path, retype_hex).parse();
}

}  // namespace hexproof::io
