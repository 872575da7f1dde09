#include "reference/io/writer_checks.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "reference/mesh/errors.h"

namespace hexproof::io {
namespace {

template <class Array>
void check_arrays(const std::vector<Array>& arrays, std::size_t count, const char* where) {
  for (const auto& a : arrays) {
    if (a.components < 1) {
      throw UsageError(std::string(where) + " array '" + a.name + "' has " + std::to_string(a.components) +
                                  " components");
    }
    if (a.values.size() != count * static_cast<std::size_t>(a.components)) {
      throw UsageError(std::string(where) + " array '" + a.name + "' has " +
                                  std::to_string(a.values.size()) + " values, expected " +
                                  std::to_string(a.components) + " x " + std::to_string(count));
    }
  }
}

}  // namespace

void check_writable(const HexMesh& mesh, const MeshFields& fields) {
  if (mesh.coords.size() % 3 != 0 || mesh.hex_vertices.size() % 8 != 0) {
    throw UsageError("malformed HexMesh: coordinate or hex array length is not a multiple of 3 or 8");
  }
  for (std::size_t i = 0; i < mesh.coords.size(); ++i) {
    if (!std::isfinite(mesh.coords[i])) {
      throw UsageError("vertex " + std::to_string(i / 3) +
                                  " has a non-finite coordinate; hexproof's readers would refuse the file");
    }
  }
  const std::size_t nv = mesh.vertex_count();
  for (std::size_t i = 0; i < mesh.hex_vertices.size(); ++i) {
    if (mesh.hex_vertices[i] >= nv) {
      throw UsageError("hex " + std::to_string(i / 8) + " references vertex " +
                                  std::to_string(mesh.hex_vertices[i]) + " but the mesh has " + std::to_string(nv));
    }
  }
  check_arrays(fields.point_data, nv, "point");
  check_arrays(fields.point_ints, nv, "point");
  check_arrays(fields.cell_data, mesh.hex_count(), "cell");
  check_arrays(fields.cell_ints, mesh.hex_count(), "cell");
}

std::string field_name(const std::string& name) {
  if (name.empty()) return "unnamed";
  std::string out = name;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u == 0x7f) c = '_';
  }
  return out;
}

}  // namespace hexproof::io
