#include "cli/validated_mesh.h"

namespace hexproof::cli {

nlohmann::json ValidatedMesh::json() const {
  nlohmann::json doc = to_json(report);
  doc["file"] = path;
  doc["format"] = read.info.format_detail.empty() ? format_name(read.info.format) : read.info.format_detail;
  return doc;
}

std::unique_ptr<ValidatedMesh> load_and_validate(const std::string& path, Progress& progress) {
  auto v = std::make_unique<ValidatedMesh>();
  v->path = path;
  progress.begin("read " + path);
  v->read = read_mesh(path);
  progress.end();
  progress.begin("topology");
  v->topo = Topology::build(v->read.mesh);
  progress.end();
  progress.begin("validate");
  v->report = validate(v->read.mesh, v->topo);
  progress.end();
  return v;
}

}  // namespace hexproof::cli
