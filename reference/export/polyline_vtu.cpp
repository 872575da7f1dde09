#include "reference/export/polyline_vtu.h"

#include <charconv>
#include <stdexcept>

#include "reference/io/atomic_file.h"
#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
void append_number(std::string& out, std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

template <class T>
void append_array(std::string& out, const char* type, const std::string& name, int components,
                  const std::vector<T>& values) {
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"" + name + "\"";
  if (components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  out += " format=\"ascii\">\n          ";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += (i % 12 == 0) ? "\n          " : " ";
    if constexpr (std::is_floating_point_v<T>) {
      append_number(out, static_cast<double>(values[i]));
    } else {
      append_number(out, static_cast<std::int64_t>(values[i]));
    }
  }
  out += "\n        </DataArray>\n";
}

// Offsets that start at 0, never decrease and end at the id count; ids that name points.
void check_lines(const Polylines& lines) {
  const std::size_t np = lines.points.size() / 3;
  if (lines.points.size() % 3 != 0) throw UsageError("polylines: the point list is not 3 coordinates per point");
  if (lines.offsets.empty() || lines.offsets.front() != 0 || lines.offsets.back() != lines.point_ids.size())
    throw UsageError("polylines: the offsets must run from 0 to the number of point ids");
  for (std::size_t l = 0; l + 1 < lines.offsets.size(); ++l) {
    if (lines.offsets[l + 1] < lines.offsets[l]) throw UsageError("polylines: the offsets decrease at line " + std::to_string(l));
  }
  for (std::uint32_t p : lines.point_ids) {
    if (p >= np) {
      throw UsageError("polylines: point id " + std::to_string(p) + " but there are " + std::to_string(np) +
                       " points");
    }
  }
}

}  // namespace

std::string polylines_vtu(const Polylines& lines) {
  check_lines(lines);
  const std::size_t np = lines.points.size() / 3, nl = lines.line_count();
  std::string out;
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  out += "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" +
         std::to_string(nl) + "\">\n";
  out += "      <Points>\n";
  append_array(out, "Float64", "Points", 3, lines.points);
  out += "      </Points>\n      <Cells>\n";
  append_array(out, "Int64", "connectivity", 1, lines.point_ids);
  append_array(out, "Int64", "offsets", 1, std::vector<std::uint32_t>(lines.offsets.begin() + 1, lines.offsets.end()));
  if (!lines.cell_types.empty() && lines.cell_types.size() != nl)
    throw UsageError("cell type list has the wrong length");
  append_array(out, "UInt8", "types", 1,
               lines.cell_types.empty() ? std::vector<std::int64_t>(nl, 4)  // VTK_POLY_LINE
                                        : std::vector<std::int64_t>(lines.cell_types.begin(), lines.cell_types.end()));
  out += "      </Cells>\n      <CellData>\n";
  for (const auto& [name, values] : lines.cell_ints) {
    if (values.size() != nl) throw UsageError("polyline cell array " + name + " has the wrong length");
    append_array(out, "Int64", name, 1, values);
  }
  out += "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

void write_polylines_vtu(const Polylines& lines, const std::filesystem::path& path) {
  const std::string text = polylines_vtu(lines);
  io::write_file_atomically(path, text);
}

}  // namespace hexproof
