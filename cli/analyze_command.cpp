// hexproof analyze MESH [--json FILE|-] [--out DIR]: the structure of a mesh: singularity
// graph, base complex, the dual (sheets and chords), base-complex sheets, their relations, the
// enhanced adjacency matrix, the main sheets, the dual surfaces with their chords, and the
// seed-001 constraints.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/explorer_output.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "cli/svg_to_png.h"
#include "cli/validated_mesh.h"
#include "reference/base_complex/base_complex.h"
#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/export/constraints_md.h"
#include "reference/export/features_vtu.h"
#include "reference/export/multilevel_export.h"
#include "reference/export/report_md.h"
#include "reference/export/structure_export.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/report/constraints_report.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/analysable.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

namespace hexproof::cli {

Command add_analyze_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("analyze",
                         "Structure of a hex mesh: validation, singularity graph, base complex, dual "
                         "sheets and chords, base-complex sheets, relations, matrix, main sheets, dual surfaces and "
                         "chords, seed-001 constraints");
  struct Args {
    std::string mesh, json, out, profile = "paper";
    double angle = 30.0;
    bool progress = false, no_lists = false, no_tags = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mesh", a->mesh, "Mesh file (.mesh, .vtk, .vtu, .ovm, optionally .gz)")->required();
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
            Progress progress(a->progress);
            const auto v = load_and_validate(a->mesh, progress);
            const ReadResult& r = v->read;
            const Topology& topo = v->topo;
            const ValidationReport& validation = v->report;
            nlohmann::json doc = v->json();
            const bool to_stdout = a->json == "-";
            try {
              require_analysable(r.mesh, topo);
            } catch (const InvalidMeshError& e) {
              // Structure is not defined on this mesh: report why, with the validation that explains it.
              doc["analysis"] = {{"done", false}, {"reason", e.what()}};
              if (!a->json.empty()) write_json(doc, a->json);
              if (!a->out.empty()) {  // the explorer still shows the validation
                const ExplorerInputs page{.title = std::filesystem::path(a->mesh).filename().string(),
                                          .summary = "file: " + a->mesh + "\n" + format_summary(validation),
                                          .reason = e.what(), .validation_json = v->json(), .mesh = &r.mesh,
                                          .topo = &topo};
                write_explorer_file(page, std::filesystem::path(a->out) / "explorer.html");
              }
              if (!to_stdout) std::cout << "file: " << a->mesh << "\n" << format_summary(validation) << std::flush;
              std::fprintf(stderr, "hexproof: cannot analyse %s: %s\n", a->mesh.c_str(), e.what());
              return 1;
            }
            progress.begin("singularities");
            const SingularityGraph sing = SingularityGraph::build(topo);
            progress.end();
            progress.begin("base complex");
            const BaseComplex bc = BaseComplex::build(topo, sing);
            progress.end();
            progress.begin("dual sheets and chords");
            const FineDual dual = FineDual::build(topo);
            progress.end();
            progress.begin("base-complex sheets, relations, main sheets");
            const SheetDecomposition sheets(bc, profile_from_name(a->profile));
            progress.end();
            progress.begin("dual surfaces, 2D base complexes, chords, main chords");
            const DualSurfaceAnalyses duals = analyse_dual_surfaces(r.mesh, topo, bc, sheets);
            progress.end();
            progress.begin("constraints");
            ConstraintOptions constraint_options;
            constraint_options.features.angle_deg = a->angle;
            if (r.mesh.feature_tags && !a->no_tags) constraint_options.features.tags = &*r.mesh.feature_tags;
            const ConstraintReport constraints = measure_constraints(r.mesh, topo, dual, constraint_options);
            progress.end();
            const std::string summary = "file: " + a->mesh + "\nmesh: " + std::to_string(r.mesh.vertex_count()) +
                                        " vertices, " + std::to_string(r.mesh.hex_count()) + " hexes, " +
                                        (validation.valid() ? "valid" : "INVALID (see hexproof validate)") + "\n" +
                                        structure_summary(topo, sing, bc) + sheets_summary(dual, sheets) +
                                        dual_surfaces_summary(duals) + constraints_summary(constraints);
            if (!a->out.empty()) {
              progress.begin("write " + a->out);
              write_structure_files(r.mesh, topo, sing, bc, a->out);
              write_matrix_files(sheets, a->out);
              ReportExtras extras;
              extras.duals = &duals;
              extras.chord_svgs = write_multilevel_files(r.mesh, topo, bc, sheets, duals, a->out);
              extras.sections = constraints_markdown(constraints);
              write_features_vtu(r.mesh, topo, dual, constraints.features, a->out);
              const ExplorerInputs page{.title = std::filesystem::path(a->mesh).filename().string(),
                                        .summary = summary, .reason = "", .validation_json = v->json(),
                                        .mesh = &r.mesh, .topo = &topo, .sing = &sing, .bc = &bc, .dual = &dual,
                                        .sheets = &sheets, .duals = &duals, .constraints = &constraints};
              extras.explorer = write_explorer_file(page, std::filesystem::path(a->out) / "explorer.html");
              write_report_md(std::filesystem::path(a->mesh).filename().string(), summary, sheets, a->out, extras);
              std::vector<std::string> svgs = {"matrix.svg", "main_matrix.svg"};
              svgs.insert(svgs.end(), extras.chord_svgs.begin(), extras.chord_svgs.end());
              if (svgs_to_png(a->out, svgs) < 0)
                std::fprintf(stderr, "hexproof: note: rsvg-convert not found, no PNG copies of the SVGs\n");
              progress.end();
            }
            if (!a->json.empty()) {
              const bool lists = !a->no_lists;
              doc["analysis"] = {{"done", true}};
              doc["singularities"] = singularities_json(topo, sing, lists);
              doc["base_complex"] = base_complex_json(topo, bc, lists);
              doc["dual"] = dual_json(dual, lists);
              add_sheet_sections(doc, sheets, lists);
              doc["dual_surfaces"] = dual_surfaces_json(duals, lists);
              doc["constraints"] = constraints_to_json(topo, constraints, lists);
              write_json(doc, a->json);
            }
            if (!to_stdout) std::cout << summary << std::flush;
            return validation.valid() ? 0 : 1;
          }};
}

}  // namespace hexproof::cli
