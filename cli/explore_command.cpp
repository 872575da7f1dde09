// hexproof explore MESH [-o FILE.html] [--profile P] [--angle DEG]: writes the interactive
// explorer, one self-contained HTML page (docs/explorer.md), and prints its path.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli/analyzed_mesh.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/explorer_output.h"
#include "cli/explorer_template.h"
#include "cli/memory_limit.h"
#include "cli/output.h"

namespace hexproof::cli {

Command add_explore_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "explore", "Write the interactive explorer of a mesh's structure: one HTML page that opens offline in a browser");
  struct Args {
    std::string mesh, output, profile = "paper";
    double angle = 30.0;
    bool no_tags = false, progress = false, all_arrays = false;
    MeshInput input;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mesh", a->mesh, "Mesh file (.mesh, .vtk, .vtu, .ovm, optionally .gz)")->required();
  add_mesh_input_options(cmd, a->input);
  cmd->add_option("-o,--output", a->output, "Page to write (default: <mesh stem>.explorer.html in the current folder)");
  cmd->add_option("--profile", a->profile, "Definition profile of the matrix and metric: paper or xu2018-code")
      ->check(CLI::IsMember({"paper", "xu2018-code"}))
      ->capture_default_str();
  cmd->add_option("--angle", a->angle,
                  "Constraints: a boundary edge is a feature when its two quads' normals differ by more than DEG degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  cmd->add_flag("--no-tags", a->no_tags, "Constraints: detect features from angles even with feature tags");
  cmd->add_flag("--all-arrays", a->all_arrays,
                "Send every array as the analysis has it, also those the page can rebuild from others (a larger "
                "page, for checking the page's own rebuilding)");
  cmd->add_flag("--progress", a->progress, "Print stage timings to stderr");
  return {cmd, [a]() {
            if (!explorer_available()) {
              std::fprintf(stderr, "hexproof: this build has no explorer (configured with HEXPROOF_EXPLORER=OFF)\n");
              return 2;
            }
            std::filesystem::path out = a->output;
            if (out.empty()) out = std::filesystem::path(a->mesh).stem().string() + ".explorer.html";
            refuse_outputs_over_inputs({a->mesh}, {out.string()});
            keep_freed_memory();
            Progress progress(a->progress);
            ExplorerHeadStart head_start;
            AnalysisOptions options = analysis_options(a->profile, a->angle, a->no_tags);
            explorer_head_start(options, head_start);
            const AnalyzedMesh m = read_and_analyze(a->mesh, options, progress, a->input);
            progress.begin("write " + out.string());
            write_explorer_file(m, out, &head_start, !a->all_arrays);
            progress.end();
            if (!m.analysis.analysed())
              std::fprintf(stderr, "hexproof: cannot analyse %s: %s (the page shows the validation)\n", a->mesh.c_str(),
                           m.analysis.refusal().c_str());
            std::cout << out.string() << "\n";
            if (!m.analysis.analysed()) return kExitRefused;
            return m.analysis.validation().valid() ? kExitSuccess : kExitInvalid;
          }};
}

}  // namespace hexproof::cli
