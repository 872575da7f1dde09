#include "cli/validated_mesh.h"

#include <string>

#include "reference/mesh/errors.h"

using namespace hexproof::validators;

using namespace hexproof::detail;

namespace hexproof::cli {

nlohmann::json ValidatedMesh::json() const {
  nlohmann::json doc = to_json(report);
  doc["file"] = path;
  doc["format"] = read.info.format_detail.empty() ? format_name(read.info.format) : read.info.format_detail;
  if (unglued) doc["unglued"] = unglue_json(*unglued);
  return doc;
}

void require_hexes(const std::string& path, const HexMesh& mesh) {
  if (mesh.hex_count() == 0) {  // no figure over nothing: validity and quality need a hex
    throw InvalidMeshError(path + ": the file holds " + std::to_string(mesh.vertex_count()) +
                           " vertices and no hexahedra; there is nothing to validate or analyse");
  }
}

std::unique_ptr<ValidatedMesh> load_and_validate(const std::string& path, Progress& progress, const MeshInput& input) {
  auto v = std::make_unique<ValidatedMesh>();
  v->path = path;
  progress.begin("read " + path);
  if (input.unglue) v->unglued.emplace();
  v->read = read_input(path, input, v->unglued ? &*v->unglued : nullptr);
  progress.end();
  require_hexes(path, v->read.mesh);
  progress.begin("topology");
  const StepProgress steps{[&progress](double fraction) { progress.fraction(fraction); }};
  v->topo = Topology::build(v->read.mesh, steps);
  progress.end();
  progress.begin("validate");
  ValidateOptions options;
  options.progress = steps;
  v->report = validate(v->read.mesh, v->topo, options);
  progress.end();
  return v;
}

}  // namespace hexproof::cli
