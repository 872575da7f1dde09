// hexproof validate MESH [--json FILE|-]: the validity checker (combinatorics, Mitchell's
// conditions in primal form, exact-sign geometry). Exit 0 when valid, 1 when not.
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "cli/validated_mesh.h"
#include "reference/mesh/seams.h"
#include "reference/report/analysis_report.h"

using namespace hexproof::validators;

namespace hexproof::cli {

Command add_validate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate",
                                 "Check a hex mesh: combinatorial validity, Mitchell's conditions, "
                                 "boundary manifoldness, orientation, Jacobians");
  struct Args {
    std::string mesh, json;
    bool progress = false;
    MeshInput input;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mesh", a->mesh, "Mesh file (.mesh, .vtk, .vtu, .ovm, optionally .gz)")->required();
  add_mesh_input_options(cmd, a->input);
  cmd->add_option("--json", a->json, "Write the report as JSON to FILE, or to stdout with '-'");
  cmd->add_flag("--progress", a->progress, "Print stage timings to stderr");
  return {cmd, [a]() {
            refuse_outputs_over_inputs({a->mesh}, {a->json});
            Progress progress(a->progress);
            const auto v = load_and_validate(a->mesh, progress, a->input);
            // A star in several fans is most often an unstitched seam: name it, and the way out.
            SeamReport seams;
            const CheckResult* link = v->report.find("vertex_link_not_sphere_or_disk");
            if (link && link->failed()) seams = find_seams(v->read.mesh);
            nlohmann::json doc = v->json();
            if (!seams.empty()) doc["seams"] = seams_json(seams);
            if (!a->json.empty()) write_json(doc, a->json);
            if (a->json != "-") {
              std::cout << "file: " << a->mesh << "\n";
              if (!seams.empty()) std::cout << "seams: " << describe_seams(seams) << "\n";
              std::cout << format_summary(v->report) << std::flush;
            }
            return v->report.valid() ? 0 : 1;
          }};
}

}  // namespace hexproof::cli
