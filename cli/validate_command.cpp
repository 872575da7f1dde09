// hexproof validate MESH [--json FILE|-]: the validity checker (combinatorics, Mitchell's
// conditions in primal form, exact-sign geometry). Exit 0 when valid, 1 when not.
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "reference/io/mesh_io.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

namespace hexproof::cli {

Command add_validate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a hex mesh: combinatorial validity, Mitchell's conditions, "
                                             "boundary manifoldness, orientation, Jacobians");
  struct Args {
    std::string mesh, json;
    bool progress = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mesh", a->mesh, "Mesh file (.mesh, .vtk, .vtu, .ovm, optionally .gz)")->required();
  cmd->add_option("--json", a->json, "Write the report as JSON to FILE, or to stdout with '-'");
  cmd->add_flag("--progress", a->progress, "Print stage timings to stderr");
  return {cmd, [a]() {
    Progress progress(a->progress);
    progress.begin("read " + a->mesh);
    const ReadResult r = read_mesh(a->mesh);
    progress.end();
    progress.begin("topology");
    const Topology topo = Topology::build(r.mesh);
    progress.end();
    progress.begin("validate");
    const ValidationReport report = validate(r.mesh, topo);
    progress.end();
    if (!a->json.empty()) {
      nlohmann::json doc = to_json(report);
      doc["file"] = a->mesh;
      doc["format"] = r.info.format_detail.empty() ? format_name(r.info.format) : r.info.format_detail;
      write_json(doc, a->json);
    }
    if (a->json != "-") std::cout << "file: " << a->mesh << "\n" << format_summary(report) << std::flush;
    return report.valid() ? 0 : 1;
  }};
}

}  // namespace hexproof::cli
