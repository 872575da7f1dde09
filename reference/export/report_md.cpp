#include "reference/export/report_md.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "reference/io/atomic_file.h"

namespace hexproof {
namespace {

constexpr std::size_t kMaxRows = 200;  // longer tables are cut, with a note; the JSON has them all

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

void write_report_md(const std::string& mesh_name, const std::string& summary, const SheetDecomposition& d,
                     const std::filesystem::path& dir, const ReportExtras& extras) {
  io::make_output_folder(dir);
  std::string out = "# " + mesh_name + "\n\n```\n" + summary + "```\n\n";
  if (extras.explorer) out += "Interactive explorer: [explorer.html](explorer.html) (opens offline in a browser).\n\n";
  out += "Definitions: hexproof's docs/definitions.md (profile `" + std::string(profile_name(d.profile())) + "`).\n\n";
  out +=
      "## Matrix view\n\nAll sheets:\n\n![matrix of all sheets](matrix.svg)\n\nMain sheets:\n\n"
      "![matrix of the main sheets](main_matrix.svg)\n\n";
  const BaseComplexSheets& sh = d.sheets();
  const SheetDecomposition::Metrics& all = d.main().all_metrics;
  const SheetDecomposition::Metrics& main_set = d.main().main_metrics;
  // [Xu18] Table 1 prints the off-diagonal norm; the full one adds the profile's diagonal.
  out += "## Complexity\n\n| norm | all sheets | main sheets |\n|---|---|---|\n| ‖M‖_F | " + num(all.frobenius) +
         " | " + num(main_set.frobenius) + " |\n| ‖M - diag(M)‖_F | " + num(all.off_diagonal_frobenius) + " | " +
         num(main_set.off_diagonal_frobenius) + " |\n\n";
  out += "## Sheets\n\n| sheet | components | I2 | I3 | side patches | c_i | main |\n|---|---|---|---|---|---|---|\n";
  for (SheetId s : sh.sheet_ids()) {
    if (s.value >= kMaxRows) break;
    const bool main = std::find(d.main().main.begin(), d.main().main.end(), s) != d.main().main.end();
    out += "| " + std::to_string(s.value) + " | " + std::to_string(sh.components(s).size()) + " | " +
           std::to_string(sh.i2(s)) + " | " + std::to_string(sh.i3(s)) + " | " +
           std::to_string(d.side_patches(s).size()) + " | " + num(all.diagonal[s.value]) + " | " + (main ? "yes" : "") +
           " |\n";
  }
  if (sh.sheet_count() > kMaxRows)
    out += "\n(first " + std::to_string(kMaxRows) + " of " + std::to_string(sh.sheet_count()) + ")\n";
  const SheetDecomposition::Relations& rel = d.relations();
  out += "\n## Relations\n\n| a | b | kind | shared components | I | p | m |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < rel.list().size() && r < kMaxRows; ++r) {
    const SheetDecomposition::Relation& x = rel.list()[r];
    out += "| " + std::to_string(x.a.value) + " | " + std::to_string(x.b.value) + " | " + relation_kind_name(x.kind) + " | " +
           std::to_string(x.shared_cells) + " | " + std::to_string(x.groups) + " | " +
           num(d.matrix().p(static_cast<std::uint32_t>(r))) + " | " +
           num(d.matrix().value(static_cast<std::uint32_t>(r))) + " |\n";
  }
  if (rel.list().size() > kMaxRows)
    out += "\n(first " + std::to_string(kMaxRows) + " of " + std::to_string(rel.list().size()) + ")\n";
  if (extras.duals != nullptr) {
    out +=
        "\n## Dual surfaces\n\nOne per sheet: faces = visits, chi = Euler characteristic, crossings = "
        "self-intersection segments; 2D base complex and chords (docs/definitions.md, \"Dual surfaces\").\n\n"
        "| sheet | faces | boundary loops | chi | orientable | crossings | 2D components | chords | main chords | "
        "complexity |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < extras.duals->size() && i < kMaxRows; ++i) {
      const DualSurfaceAnalysis& a = *(*extras.duals)[i];
      const PolygonSurface& s = a.dual().surface;
      out += "| " + std::to_string(a.dual().sheet.value) + " | " + std::to_string(s.face_count()) + " | " +
             std::to_string(s.boundary_loop_count()) + " | " + std::to_string(s.euler_characteristic()) + " | " +
             (s.orientable() ? "yes" : "no") + " | " + std::to_string(a.dual().crossings) + " | " +
             std::to_string(a.complex().component_count()) + " | " + std::to_string(a.chords().sheets().sheet_count()) +
             " | " + std::to_string(a.chords().main().main.size()) + " | " + num(a.complexity()) + " |\n";
    }
    if (extras.duals->size() > kMaxRows)
      out += "\n(first " + std::to_string(kMaxRows) + " of " + std::to_string(extras.duals->size()) + ")\n";
    for (const std::string& svg : extras.chord_svgs) out.append("\n![").append(svg).append("](").append(svg).append(")\n");
  }
  out += extras.sections;
  out +=
      "\n## Files\n\n- `base_complex.vtu`: hexes coloured by `component`, with `singular_edge_count`\n"
      "- `singularities.vtu`: singular curves with `valence`\n";
  if (extras.duals != nullptr) {
    out +=
        "- `sheets.vtu`: hexes with `main_sheet` and one `main_sheet_<id>` array per main sheet\n"
        "- `dual_surfaces.vtu`: mid-quads of every hex, with `sheet`, `component`, `main`\n"
        "- `dual_surfaces_coarse.vtu`: one polygon per sheet visit, with `sheet`, `component`, `component_2d`\n"
        "- `chords.vtu`: chord skeletons with `chord`, `sheet`, `main_chord`\n";
  }
  io::write_file_atomically(dir / "report.md", out);
}

}  // namespace hexproof
