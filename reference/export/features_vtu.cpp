#include "reference/export/features_vtu.h"

#include <charconv>
#include <fstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace hexproof {
namespace {

// The VTK XML layout of polyline_vtu.cpp, with one cell type per cell instead of polylines only.
template <class T>
void append_array(std::string& out, const char* type, const char* name, int components, const std::vector<T>& values) {
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\"";
  if (components != 1) {
    out += " NumberOfComponents=\"";
    out += std::to_string(components);
    out += "\"";
  }
  out += " format=\"ascii\">\n          ";
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += (i % 12 == 0) ? "\n          " : " ";
    std::to_chars_result r;
    if constexpr (std::is_floating_point_v<T>) {
      r = std::to_chars(buf, buf + sizeof buf, static_cast<double>(values[i]));
    } else {
      r = std::to_chars(buf, buf + sizeof buf, static_cast<std::int64_t>(values[i]));
    }
    out.append(buf, r.ptr);
  }
  out += "\n        </DataArray>\n";
}

}  // namespace

std::string features_vtu(const HexMesh& mesh, const Topology& topo, const FineDual& dual, const BoundaryFeatures& ft) {
  std::vector<std::int64_t> connectivity, offsets, kind, surface, sheet, curve, vertex;
  std::vector<std::uint8_t> types;
  auto close_cell = [&](std::uint8_t type, int k, std::int64_t surf, std::int64_t sh, std::int64_t cu,
                        std::int64_t ve) {
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(type);
    kind.push_back(k);
    surface.push_back(surf);
    sheet.push_back(sh);
    curve.push_back(cu);
    vertex.push_back(ve);
  };
  for (FaceId f : ft.boundary_faces) {
    for (VertexId v : topo.face_vertices(f)) connectivity.push_back(v.value);
    close_cell(9, 0, ft.surface_of_face[f.value], capturing_sheet(topo, dual, f), -1, -1);  // VTK_QUAD
  }
  for (std::size_t c = 0; c < ft.curves.chains.size(); ++c) {
    for (VertexId v : ft.curves.vertices[c]) connectivity.push_back(v.value);
    if (ft.curves.chains[c].closed) connectivity.push_back(ft.curves.vertices[c][0].value);  // close the loop
    close_cell(4, 1, -1, -1, static_cast<std::int64_t>(c), -1);                              // VTK_POLY_LINE
  }
  for (std::size_t i = 0; i < ft.vertices.size(); ++i) {
    connectivity.push_back(ft.vertices[i].value);
    close_cell(1, 2, -1, -1, -1, static_cast<std::int64_t>(i));  // VTK_VERTEX
  }
  std::string out;
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  out += "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"";
  out += std::to_string(mesh.vertex_count());
  out += "\" NumberOfCells=\"";
  out += std::to_string(types.size());
  out += "\">\n      <Points>\n";
  append_array(out, "Float64", "Points", 3, mesh.coords);
  out += "      </Points>\n      <Cells>\n";
  append_array(out, "Int64", "connectivity", 1, connectivity);
  append_array(out, "Int64", "offsets", 1, offsets);
  append_array(out, "UInt8", "types", 1, types);
  out += "      </Cells>\n      <CellData>\n";
  append_array(out, "Int64", "kind", 1, kind);
  append_array(out, "Int64", "surface", 1, surface);
  append_array(out, "Int64", "capturing_sheet", 1, sheet);
  append_array(out, "Int64", "curve", 1, curve);
  append_array(out, "Int64", "vertex", 1, vertex);
  out += "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

void write_features_vtu(const HexMesh& mesh, const Topology& topo, const FineDual& dual, const BoundaryFeatures& ft,
                        const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "features.vtu";
  const std::string text = features_vtu(mesh, topo, dual, ft);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace hexproof
