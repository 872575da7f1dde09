// hexproof constraints MESH [--json FILE|-] [--out DIR] [--angle DEG] [--no-tags]: the boundary and quality
// constraints of [SJ08] measured on a mesh (docs/constraints.md): boundary features, which
// sheets capture each surface, which chords follow each curve, centroids at each vertex, the
// quality of every dual sheet, doublets and near-doublets.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/output.h"
#include "cli/progress.h"
#include "cli/validated_mesh.h"
#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/export/features_vtu.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/seams.h"
#include "reference/report/analysis_report.h"
#include "reference/report/constraints_report.h"
#include "reference/topology/analysable.h"

namespace hexproof::cli {

Command add_constraints_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("constraints",
                                 "[SJ08] constraints: boundary features, sheets capturing surfaces, chords "
                                 "following curves, centroids at vertices, sheet quality, doublets");
  struct Args {
    std::string mesh, json, out;
    double angle = 30.0;
    bool progress = false, no_tags = false;
    MeshInput input;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("mesh", a->mesh, "Mesh file (.mesh, .vtk, .vtu, .ovm, optionally .gz)")->required();
  add_mesh_input_options(cmd, a->input);
  cmd->add_option("--json", a->json, "Write the report as JSON to FILE, or to stdout with '-'");
  cmd->add_option("--out", a->out, "Write features.vtu (surfaces, curves and vertices for ParaView) into DIR");
  cmd->add_option("--angle", a->angle,
                  "A boundary edge is a feature when its two quads' normals differ by more than DEG degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  cmd->add_flag("--no-tags", a->no_tags,
                "Detect features from angles even when the file carries feature tags (Medit Edges/Ridges/Corners)");
  cmd->add_flag("--progress", a->progress, "Print stage timings to stderr");
  return {cmd, [a]() {
            refuse_outputs_over_inputs({a->mesh}, {a->json}, a->out);
            Progress progress(a->progress);
            const auto v = load_and_validate(a->mesh, progress, a->input);
            const HexMesh& mesh = v->read.mesh;
            const Topology& topo = v->topo;
            nlohmann::json doc = v->json();
            const bool to_stdout = a->json == "-";
            try {
              require_analysable(mesh, topo);
            } catch (const InvalidMeshError& e) {
              doc["analysis"] = {{"done", false}, {"reason", e.what()}};
              if (const SeamReport seams = find_seams(mesh); !seams.empty()) doc["analysis"]["seams"] = seams_json(seams);
              if (!a->json.empty()) write_json(doc, a->json);
              if (!to_stdout) std::cout << "file: " << a->mesh << "\n" << refusal_line(e.what()) << std::flush;
              std::fprintf(stderr, "hexproof: cannot analyse %s: %s\n", a->mesh.c_str(), e.what());
              return kExitRefused;
            }
            progress.begin("dual sheets and chords");
            const FineDual dual = FineDual::build(topo);
            progress.end();
            progress.begin("constraints");
            ConstraintOptions options;
            options.features.angle_deg = a->angle;
            if (mesh.feature_tags && !a->no_tags) options.features.tags = &*mesh.feature_tags;
            const ConstraintReport report = measure_constraints(mesh, topo, dual, options);
            progress.end();
            if (!a->out.empty()) {
              progress.begin("write " + a->out);
              write_features_vtu(mesh, topo, dual, report.features, a->out);
              progress.end();
            }
            if (!a->json.empty()) {
              doc["analysis"] = {{"done", true}};
              doc["constraints"] = constraints_to_json(topo, report);
              write_json(doc, a->json);
            }
            const bool valid = v->report.valid();
            if (!to_stdout) {
              std::cout << "file: " << a->mesh << "\nmesh: " << mesh.vertex_count() << " vertices, " << mesh.hex_count()
                        << " hexes, " << (valid ? "valid" : "INVALID (see hexproof validate)") << "\n"
                        << constraints_summary(report) << std::flush;
            }
            return valid ? 0 : 1;
          }};
}

}  // namespace hexproof::cli
