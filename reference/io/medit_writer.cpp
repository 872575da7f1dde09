#include "reference/io/medit_writer.h"

#include "reference/io/number_format.h"
#include "reference/io/writer_checks.h"

namespace hexproof::io {

std::string write_medit(const HexMesh& mesh) {
  check_writable(mesh, {});
  std::string out;
  out.reserve(64 + mesh.coords.size() * 20 + mesh.hex_vertices.size() * 8);
  out += "MeshVersionFormatted 2\nDimension 3\n\nVertices\n";
  append_number(out, std::uint64_t{mesh.vertex_count()});
  out += '\n';
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    for (int k = 0; k < 3; ++k) {
      append_number(out, mesh.coords[3 * v + k]);
      out += ' ';
    }
    out += "0\n";
  }
  out += "\nHexahedra\n";
  append_number(out, std::uint64_t{mesh.hex_count()});
  out += '\n';
  for (std::size_t h = 0; h < mesh.hex_count(); ++h) {
    for (int k = 0; k < 8; ++k) {
      append_number(out, std::uint64_t{mesh.hex_vertices[8 * h + k]} + 1);
      out += ' ';
    }
    out += "0\n";
  }
  out += "\nEnd\n";
  return out;
}

}  // namespace hexproof::io
