#include "reference/export/multilevel_export.h"

#include <algorithm>

#include "reference/export/matrix_svg.h"
#include "reference/export/polyline_vtu.h"
#include "reference/io/atomic_file.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/reference_cell.h"

namespace hexproof {
namespace {

constexpr std::uint8_t kVtkQuad = 9, kVtkPolygon = 7;

// The four local edges of each axis in cyclic order around it.
constexpr std::array<std::array<int, 4>, 3> kAxisRing{{{0, 1, 3, 2}, {4, 5, 7, 6}, {8, 9, 10, 11}}};

void write_sheets_vtu(const HexMesh& mesh, const BaseComplex& bc, const SheetDecomposition& sheets,
                      const std::filesystem::path& path) {
  const auto& main = sheets.main().main;
  const std::size_t nh = mesh.hex_count(), nc = bc.component_count();
  MeshFields fields;
  IntArray first{"main_sheet", 1, std::vector<std::int64_t>(nh, -1)};
  std::vector<std::int64_t> multiplicity(nc);
  for (const SheetId sheet : main) {
    const std::uint32_t s = sheet.value;
    std::fill(multiplicity.begin(), multiplicity.end(), 0);
    for (const SheetVisit& v : sheets.sheets().visits(sheet)) multiplicity[v.component.value] = v.multiplicity;
    IntArray a{"main_sheet_" + std::to_string(s), 1, {}};
    a.values.reserve(nh);
    for (HexId h : mesh.hexes()) {
      const std::int64_t m = multiplicity[bc.component_of_hex(h).value];
      a.values.push_back(m);
      if (m > 0 && first.values[h.value] < 0) first.values[h.value] = s;  // main ids increase: first is smallest
    }
    fields.cell_ints.push_back(std::move(a));
  }
  fields.cell_ints.insert(fields.cell_ints.begin(), std::move(first));
  write_mesh(mesh, path, fields);
}

void write_fine_dual_vtu(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc,
                         const SheetDecomposition& sheets, const std::filesystem::path& path) {
  const std::size_t ne = topo.edge_count(), nh = mesh.hex_count();
  std::vector<std::uint8_t> is_main(sheets.sheets().sheet_count(), 0);
  for (const SheetId s : sheets.main().main) is_main[s.value] = 1;
  // One point per mesh edge used, at its midpoint, numbered in edge order.
  std::vector<std::uint32_t> point_of_edge(ne, 0xFFFFFFFFu);
  Polylines quads;
  std::vector<std::int64_t> sheet, component, main;
  std::uint32_t next = 0;
  for (EdgeId e : topo.edges()) {
    const auto ends = topo.edge_vertices(e);
    const Point3 a = mesh.point(ends[0]), b = mesh.point(ends[1]);
    quads.points.insert(quads.points.end(), {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2});
    point_of_edge[e.value] = next++;
  }
  for (HexId h : mesh.hexes()) {
    const std::uint32_t c = bc.component_of_hex(h).value;
    for (int axis = 0; axis < 3; ++axis) {
      const std::uint32_t d = bc.hex_direction(h, axis);
      const std::uint32_t s = d < 3 ? sheets.sheets().sheet_of(ComponentId(c), d).value : kNone;
      for (int le : kAxisRing[axis]) quads.point_ids.push_back(point_of_edge[topo.hex_edge(h, le).value]);
      quads.offsets.push_back(static_cast<std::uint32_t>(quads.point_ids.size()));
      sheet.push_back(s == kNone ? -1 : static_cast<std::int64_t>(s));
      component.push_back(c);
      main.push_back(s != kNone && is_main[s]);
    }
  }
  quads.cell_types.assign(3 * nh, kVtkQuad);
  quads.cell_ints = {{"sheet", std::move(sheet)}, {"component", std::move(component)}, {"main", std::move(main)}};
  write_polylines_vtu(quads, path);
}

void write_coarse_dual_vtu(const DualSurfaceAnalyses& duals, const std::filesystem::path& path) {
  Polylines faces;
  std::vector<std::int64_t> sheet, component, component_2d;
  for (const auto& a : duals) {
    const PolygonSurface& s = a->dual().surface;
    const auto base = static_cast<std::uint32_t>(faces.points.size() / 3);
    faces.points.insert(faces.points.end(), s.points().begin(), s.points().end());
    for (std::uint32_t f = 0; f < s.face_count(); ++f) {
      for (std::uint32_t v : s.face_vertices(f)) faces.point_ids.push_back(base + v);
      faces.offsets.push_back(static_cast<std::uint32_t>(faces.point_ids.size()));
      faces.cell_types.push_back(s.face_vertices(f).size() == 4 ? kVtkQuad : kVtkPolygon);
      sheet.push_back(a->dual().sheet.value);
      component.push_back(a->dual().face_component[f].value);
      component_2d.push_back(a->complex().component_of_face(f).value);
    }
  }
  faces.cell_ints = {
      {"sheet", std::move(sheet)}, {"component", std::move(component)}, {"component_2d", std::move(component_2d)}};
  write_polylines_vtu(faces, path);
}

void write_chords_vtu(const DualSurfaceAnalyses& duals, const std::filesystem::path& path) {
  Polylines lines;
  std::vector<std::int64_t> chord, sheet, main_chord;
  for (const auto& a : duals) {
    const ChordSkeletons& k = a->skeletons();
    const auto& main = a->chords().main().main;
    const auto base = static_cast<std::uint32_t>(lines.points.size() / 3);
    lines.points.insert(lines.points.end(), k.points.begin(), k.points.end());
    for (std::uint32_t line = 0; line < k.line_chord.size(); ++line) {
      for (std::uint32_t p : k.lines[line]) lines.point_ids.push_back(base + p);
      lines.offsets.push_back(static_cast<std::uint32_t>(lines.point_ids.size()));
      chord.push_back(k.line_chord[line]);
      sheet.push_back(a->dual().sheet.value);
      main_chord.push_back(std::binary_search(main.begin(), main.end(), ChordId(k.line_chord[line])));
    }
  }
  lines.cell_ints = {{"chord", std::move(chord)}, {"sheet", std::move(sheet)}, {"main_chord", std::move(main_chord)}};
  write_polylines_vtu(lines, path);
}

}  // namespace

std::vector<std::string> write_multilevel_files(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc,
                                                const SheetDecomposition& sheets, const DualSurfaceAnalyses& duals,
                                                const std::filesystem::path& dir) {
  io::make_output_folder(dir);
  write_sheets_vtu(mesh, bc, sheets, dir / "sheets.vtu");
  write_fine_dual_vtu(mesh, topo, bc, sheets, dir / "dual_surfaces.vtu");
  write_coarse_dual_vtu(duals, dir / "dual_surfaces_coarse.vtu");
  write_chords_vtu(duals, dir / "chords.vtu");
  std::vector<std::string> svgs;
  for (const SheetId sheet : sheets.main().main) {
    const std::uint32_t s = sheet.value;
    const DualSurfaceAnalysis& a = *duals[s];
    const auto chords = a.chords().sheets().sheet_ids();
    const std::vector<ChordId> all(chords.begin(), chords.end());
    const std::string name = "chord_matrix_sheet_" + std::to_string(s) + ".svg";
    write_matrix_svg(a.chords().matrix(), all,
                     "Chords of sheet " + std::to_string(s) + " (" + profile_name(a.chords().profile()) + ")",
                     dir / name, "C");
    svgs.push_back(name);
  }
  return svgs;
}

}  // namespace hexproof
