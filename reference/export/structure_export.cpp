#include "reference/export/structure_export.h"

#include "reference/export/matrix_svg.h"
#include "reference/export/polyline_vtu.h"
#include "reference/io/atomic_file.h"
#include "reference/io/mesh_io.h"

namespace hexproof {

void write_structure_files(const HexMesh& mesh, const Topology& topo, const SingularityGraph& sing,
                           const BaseComplex& bc, const std::filesystem::path& dir) {
  io::make_output_folder(dir);
  MeshFields fields;
  IntArray component{"component", 1, {}}, singular{"singular_edge_count", 1, {}};
  component.values.reserve(mesh.hex_count());
  singular.values.reserve(mesh.hex_count());
  for (HexId h : mesh.hexes()) {
    component.values.push_back(bc.component_of_hex(h).value);
    std::int64_t n = 0;
    for (int e = 0; e < 12; ++e) n += sing.edge_irregular(topo.hex_edge(h, e));
    singular.values.push_back(n);
  }
  fields.cell_ints = {std::move(component), std::move(singular)};
  write_mesh(mesh, dir / "base_complex.vtu", fields);

  Polylines lines;
  lines.points = mesh.coords;
  std::vector<std::int64_t> valence, curve, boundary;
  for (CurveId c : sing.curves()) {
    for (VertexId v : sing.curve_vertices(c)) lines.point_ids.push_back(v.value);
    if (sing.curve(c).closed) lines.point_ids.push_back(sing.curve_vertices(c)[0].value);  // close the loop
    lines.offsets.push_back(static_cast<std::uint32_t>(lines.point_ids.size()));
    valence.push_back(sing.curve(c).valence);
    curve.push_back(c.value);
    boundary.push_back(sing.curve(c).on_boundary ? 1 : 0);
  }
  lines.cell_ints = {{"valence", valence}, {"curve", curve}, {"boundary", boundary}};
  write_polylines_vtu(lines, dir / "singularities.vtu");
}

void write_matrix_files(const SheetDecomposition& sheets, const std::filesystem::path& dir) {
  io::make_output_folder(dir);
  const auto ids = sheets.sheets().sheet_ids();
  const std::vector<SheetId> all(ids.begin(), ids.end());
  const std::string profile = profile_name(sheets.profile());
  write_matrix_svg(sheets.matrix(), all, "All sheets (" + profile + ")", dir / "matrix.svg");
  write_matrix_svg(sheets.matrix(), sheets.main().main, "Main sheets (" + profile + ")", dir / "main_matrix.svg");
}

}  // namespace hexproof
