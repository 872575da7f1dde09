// hexproof analyze MESH [--json FILE|-] [--out DIR]: the structure of a mesh: singularity
// graph, base complex, the dual (sheets and chords), base-complex sheets, their relations, the
// enhanced adjacency matrix, the main sheets, the dual surfaces with their chords, and the
// [SJ08] constraints.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/analyzed_mesh.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/explorer_output.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "cli/svg_to_png.h"
#include "reference/analysis/analysis.h"
#include "reference/export/constraints_md.h"
#include "reference/export/features_vtu.h"
#include "reference/export/multilevel_export.h"
#include "reference/export/report_md.h"
#include "reference/export/structure_export.h"
#include "reference/io/atomic_file.h"
#include "reference/io/mesh_io.h"
#include "reference/report/analysis_report.h"
#include "validators/validate.h"

using namespace hexproof::validators;

namespace hexproof::cli {

namespace {

// The files of `--out DIR`: ParaView files, matrix views (with PNG copies) and report.md.
void write_out_dir(const AnalyzedMesh& m, const std::string& summary, const std::string& out,
                   ExplorerHeadStart& head_start) {
  const Analysis& an = m.analysis;
  const HexMesh& mesh = an.mesh();
  const Topology& topo = an.topology();
  write_structure_files(mesh, topo, an.singularities(), an.base_complex(), out);
  write_matrix_files(an.sheets(), out);
  ReportExtras extras;
  extras.duals = &an.dual_surfaces();
  extras.chord_svgs = write_multilevel_files(mesh, topo, an.base_complex(), an.sheets(), an.dual_surfaces(), out);
  extras.sections = constraints_markdown(an.constraints());
  write_features_vtu(mesh, topo, an.fine_dual(), an.constraints().features, out);
  extras.explorer = write_explorer_file(m, std::filesystem::path(out) / "explorer.html", &head_start);
  write_report_md(std::filesystem::path(m.path).filename().string(), summary, an.sheets(), out, extras);
  std::vector<std::string> svgs = {"matrix.svg", "main_matrix.svg"};
  svgs.insert(svgs.end(), extras.chord_svgs.begin(), extras.chord_svgs.end());
  if (svgs_to_png(out, svgs) < 0)
    std::fprintf(stderr, "hexproof: note: rsvg-convert not found, no PNG copies of the SVGs\n");
}

}  // namespace

Command add_analyze_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("analyze",
                         "Structure of a hex mesh: validation, singularity graph, base complex, dual "
                         "sheets and chords, base-complex sheets, relations, matrix, main sheets, dual surfaces and "
                         "chords, [SJ08] constraints");
  struct Args {
    std::string mesh, json, out, profile = "paper";
    double angle = 30.0;
    bool progress = false, no_lists = false, no_tags = false;
    MeshInput input;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mesh", a->mesh, "Mesh file (.mesh, .vtk, .vtu, .ovm, optionally .gz)")->required();
  add_mesh_input_options(cmd, a->input);
  cmd->add_option("--json", a->json, "Write the report as JSON to FILE, or to stdout with '-'");
  cmd->add_option(
      "--out", a->out,
      "Write report.md, ParaView files (base_complex.vtu, singularities.vtu, sheets.vtu, "
      "dual_surfaces.vtu, dual_surfaces_coarse.vtu, chords.vtu, features.vtu), the interactive explorer.html and the matrix views (matrix.svg, "
      "main_matrix.svg, chord_matrix_sheet_<id>.svg, with PNG copies when rsvg-convert is installed) "
      "into DIR");
  cmd->add_option("--profile", a->profile, "Definition profile of the matrix and metric: paper or xu2018-code")
      ->check(CLI::IsMember({"paper", "xu2018-code"}))
      ->capture_default_str();
  cmd->add_option("--angle", a->angle,
                  "Constraints: a boundary edge is a feature when its two quads' normals differ by more than DEG "
                  "degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  cmd->add_flag("--no-tags", a->no_tags,
                "Constraints: detect features from angles even when the file carries feature tags");
  cmd->add_flag("--no-lists", a->no_lists, "JSON with counts and per-sheet summaries only, no per-entity lists");
  cmd->add_flag("--progress", a->progress, "Print stage timings to stderr");
  return {cmd, [a]() {
            refuse_outputs_over_inputs({a->mesh}, {a->json}, a->out);
            Progress progress(a->progress);
            AnalysisOptions options = analysis_options(a->profile, a->angle, a->no_tags);
            // What only some outputs read is not kept without them: the vertex-to-hex map after
            // validation (the --out explorer's feature vertices; about 37 bytes per hex) and the
            // fine dual's hex lists (JSON lists and --out; about 24 bytes per hex).
            options.keep_vertex_hexes = !a->out.empty();
            options.keep_dual_hex_lists = !a->out.empty() || (!a->json.empty() && !a->no_lists);
            ExplorerHeadStart head_start;  // the --out page's dual-surface arrays, beside the constraints
            if (!a->out.empty()) explorer_head_start(options, head_start);
            const AnalyzedMesh m = read_and_analyze(a->mesh, options, progress, a->input);
            const Analysis& an = m.analysis;
            const bool to_stdout = a->json == "-";
            if (!an.analysed()) {
              // Structure is not defined on this mesh: report why, with the validation that explains it.
              if (!a->json.empty()) write_json(m.with_source(analysis_json(an)), a->json);
              if (!a->out.empty()) {  // the explorer still shows the validation
                io::make_output_folder(a->out);
                write_explorer_file(m, std::filesystem::path(a->out) / "explorer.html");
              }
              if (!to_stdout) std::cout << m.summary() << std::flush;
              std::fprintf(stderr, "hexproof: cannot analyse %s: %s\n", a->mesh.c_str(), an.refusal().c_str());
              return kExitRefused;
            }
            const std::string summary = m.summary();
            if (!a->out.empty()) {
              progress.begin("write " + a->out);
              write_out_dir(m, summary, a->out, head_start);
              progress.end();
            }
            if (!a->json.empty()) {
              progress.begin("write JSON");
              DeferredJson deferred;  // large lists, written straight to the file
              write_json(m.with_source(analysis_json(an, !a->no_lists, &deferred)), a->json, deferred);
              progress.end();
            }
            if (!to_stdout) std::cout << summary << std::flush;
            return an.validation().valid() ? kExitSuccess : kExitInvalid;
          }};
}

}  // namespace hexproof::cli
