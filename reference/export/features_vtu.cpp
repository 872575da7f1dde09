#include "reference/export/features_vtu.h"

#include <stdexcept>
#include <vector>

#include "reference/export/polyline_vtu.h"
#include "reference/io/atomic_file.h"

namespace hexproof {

std::string features_vtu(const HexMesh& mesh, const Topology& topo, const FineDual& dual, const BoundaryFeatures& ft) {
  Polylines cells;  // quads, polylines and vertices in one grid
  cells.points = mesh.coords;
  std::vector<std::int64_t> kind, surface, sheet, curve, vertex;
  auto close_cell = [&](std::uint8_t type, int k, std::int64_t surf, std::int64_t sh, std::int64_t cu,
                        std::int64_t ve) {
    cells.offsets.push_back(static_cast<std::uint32_t>(cells.point_ids.size()));
    cells.cell_types.push_back(type);
    kind.push_back(k);
    surface.push_back(surf);
    sheet.push_back(sh);
    curve.push_back(cu);
    vertex.push_back(ve);
  };
  for (FaceId f : ft.boundary_faces) {
    for (VertexId v : topo.face_vertices(f)) cells.point_ids.push_back(v.value);
    close_cell(9, 0, ft.surface_of_face[f.value], capturing_sheet(topo, dual, f), -1, -1);  // VTK_QUAD
  }
  for (std::size_t c = 0; c < ft.curves.chains.size(); ++c) {
    for (VertexId v : ft.curves.vertices[c]) cells.point_ids.push_back(v.value);
    if (ft.curves.chains[c].closed) cells.point_ids.push_back(ft.curves.vertices[c][0].value);  // close the loop
    close_cell(4, 1, -1, -1, static_cast<std::int64_t>(c), -1);                                 // VTK_POLY_LINE
  }
  for (std::size_t i = 0; i < ft.vertices.size(); ++i) {
    cells.point_ids.push_back(ft.vertices[i].value);
    close_cell(1, 2, -1, -1, -1, static_cast<std::int64_t>(i));  // VTK_VERTEX
  }
  cells.cell_ints = {{"kind", std::move(kind)},
                     {"surface", std::move(surface)},
                     {"capturing_sheet", std::move(sheet)},
                     {"curve", std::move(curve)},
                     {"vertex", std::move(vertex)}};
  return polylines_vtu(cells);
}

void write_features_vtu(const HexMesh& mesh, const Topology& topo, const FineDual& dual, const BoundaryFeatures& ft,
                        const std::filesystem::path& dir) {
  io::make_output_folder(dir);
  const std::filesystem::path path = dir / "features.vtu";
  const std::string text = features_vtu(mesh, topo, dual, ft);
  io::write_file_atomically(path, text);
}

}  // namespace hexproof
