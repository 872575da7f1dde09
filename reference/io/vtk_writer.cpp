#include "reference/io/vtk_writer.h"

#include <limits>
#include <stdexcept>

#include "reference/io/binary_values.h"
#include "reference/io/number_format.h"
#include "reference/io/writer_checks.h"
#include "reference/mesh/errors.h"

namespace hexproof::io {
namespace {

void append_count(std::string& out, std::size_t n) { append_number(out, std::uint64_t{n}); }

void write_field(std::string& out, const char* section, std::size_t count, const std::vector<DataArray>& doubles,
                 const std::vector<IntArray>& ints) {
  if (doubles.empty() && ints.empty()) return;
  out += section;
  out += ' ';
  append_count(out, count);
  out += "\nFIELD FieldData ";
  append_count(out, doubles.size() + ints.size());
  out += '\n';
  for (const auto& a : doubles) {
    out += field_name(a.name) + ' ';
    append_count(out, static_cast<std::size_t>(a.components));
    out += ' ';
    append_count(out, count);
    out += " double\n";
    for (double v : a.values) append_double(out, v, true);
    out += '\n';
  }
  for (const auto& a : ints) {
    bool fits = true;
    for (std::int64_t v : a.values) {
      fits = fits && v >= std::numeric_limits<std::int32_t>::min() && v <= std::numeric_limits<std::int32_t>::max();
    }
    out += field_name(a.name) + ' ';
    append_count(out, static_cast<std::size_t>(a.components));
    out += ' ';
    append_count(out, count);
    out += fits ? " int\n" : " long\n";
    for (std::int64_t v : a.values) append_uint(out, static_cast<std::uint64_t>(v), fits ? 4 : 8, true);
    out += '\n';
  }
}

}  // namespace

std::string write_vtk_legacy(const HexMesh& mesh, const MeshFields& fields) {
  check_writable(mesh, fields);
  const std::size_t nv = mesh.vertex_count(), nh = mesh.hex_count();
  if (nv > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      9 * nh > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw UsageError("mesh too large for legacy VTK's 32-bit cell entries; write .vtu");
  }
  std::string out;
  out.reserve(256 + 24 * nv + 40 * nh);
  out += "# vtk DataFile Version 4.2\nwritten by hexproof\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS ";
  append_count(out, nv);
  out += " double\n";
  for (double c : mesh.coords) append_double(out, c, true);
  out += "\nCELLS ";
  append_count(out, nh);
  out += ' ';
  append_count(out, 9 * nh);
  out += '\n';
  for (std::size_t h = 0; h < nh; ++h) {
    append_uint(out, 8, 4, true);
    for (int k = 0; k < 8; ++k) append_uint(out, mesh.hex_vertices[8 * h + k], 4, true);
  }
  out += "\nCELL_TYPES ";
  append_count(out, nh);
  out += '\n';
  for (std::size_t h = 0; h < nh; ++h) append_uint(out, 12, 4, true);
  out += '\n';
  write_field(out, "POINT_DATA", nv, fields.point_data, fields.point_ints);
  write_field(out, "CELL_DATA", nh, fields.cell_data, fields.cell_ints);
  return out;
}

}  // namespace hexproof::io
