#include "reference/io/vtu_writer.h"

#include "reference/io/base64.h"
#include "reference/io/binary_values.h"
#include "reference/io/number_format.h"
#include "reference/io/writer_checks.h"
#include "reference/io/xml_escape.h"

namespace hexproof::io {
namespace {


// One inline base64 DataArray: UInt64 byte count, then the data, as one base64 stream.
void write_array(std::string& out, const char* indent, const char* type, const std::string& name,
                 std::size_t components, const std::string& data) {
  out += indent;
  out += "<DataArray type=\"";
  out += type;
  out += "\" Name=\"" + xml_escape(name) + "\" NumberOfComponents=\"";
  append_number(out, std::uint64_t{components});
  out += "\" format=\"binary\">\n";
  out += indent;
  out += "  ";
  std::string block;
  block.reserve(8 + data.size());
  append_uint(block, data.size(), 8, false);
  block += data;
  out += base64_encode(block);
  out += '\n';
  out += indent;
  out += "</DataArray>\n";
}

void write_fields(std::string& out, const char* element, const std::vector<DataArray>& doubles,
                  const std::vector<IntArray>& ints) {
  if (doubles.empty() && ints.empty()) return;
  out += "      <";
  out += element;
  out += ">\n";
  for (const auto& a : doubles) {
    std::string data;
    data.reserve(8 * a.values.size());
    for (double v : a.values) append_double(data, v, false);
    write_array(out, "        ", "Float64", field_name(a.name), static_cast<std::size_t>(a.components), data);
  }
  for (const auto& a : ints) {
    std::string data;
    data.reserve(8 * a.values.size());
    for (std::int64_t v : a.values) append_uint(data, static_cast<std::uint64_t>(v), 8, false);
    write_array(out, "        ", "Int64", field_name(a.name), static_cast<std::size_t>(a.components), data);
  }
  out += "      </";
  out += element;
  out += ">\n";
}

}  // namespace

std::string write_vtu(const HexMesh& mesh, const MeshFields& fields) {
  check_writable(mesh, fields);
  const std::size_t nv = mesh.vertex_count(), nh = mesh.hex_count();
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"";
  append_number(out, std::uint64_t{nv});
  out += "\" NumberOfCells=\"";
  append_number(out, std::uint64_t{nh});
  out += "\">\n";
  write_fields(out, "PointData", fields.point_data, fields.point_ints);
  write_fields(out, "CellData", fields.cell_data, fields.cell_ints);

  std::string data;
  out += "      <Points>\n";
  data.reserve(8 * mesh.coords.size());
  for (double c : mesh.coords) append_double(data, c, false);
  write_array(out, "        ", "Float64", "Points", 3, data);
  out += "      </Points>\n      <Cells>\n";
  data.clear();
  for (std::uint32_t v : mesh.hex_vertices) append_uint(data, v, 8, false);
  write_array(out, "        ", "Int64", "connectivity", 1, data);
  data.clear();
  for (std::size_t h = 1; h <= nh; ++h) append_uint(data, 8 * h, 8, false);
  write_array(out, "        ", "Int64", "offsets", 1, data);
  data.assign(nh, static_cast<char>(12));
  write_array(out, "        ", "UInt8", "types", 1, data);
  out += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

}  // namespace hexproof::io
