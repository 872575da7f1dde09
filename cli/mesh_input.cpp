#include "cli/mesh_input.h"

#include <cstdio>

namespace hexproof::cli {

namespace {

void note_unglued(const std::string& path, const UnglueReport& r) {
  if (r.split.empty()) {
    std::fprintf(stderr, "hexproof: note: %s: --unglue found no unstitched seam, nothing split\n", path.c_str());
    return;
  }
  std::string ids;
  for (std::size_t i = 0; i < r.split.size() && i < 10; ++i) ids += (i ? ", " : "") + std::to_string(r.split[i]);
  if (r.split.size() > 10) ids += ", ...";
  std::fprintf(stderr,
               "hexproof: note: %s: --unglue split %zu vertices whose hexes form separate fans (%s) into %zu new "
               "vertices, numbered from %zu\n",
               path.c_str(), r.split.size(), ids.c_str(), r.new_vertices(),
               static_cast<std::size_t>(r.copies.items.front()));
}

}  // namespace

void add_mesh_input_options(CLI::App* cmd, MeshInput& input) {
  cmd->add_flag("--retype-hex", input.retype_hex,
                "Legacy VTK: read cells of 8 point ids as hexahedra whatever their declared type (files that "
                "type hexahedra as tetrahedra, 10); prints how many were retyped");
  cmd->add_flag("--unglue", input.unglue,
                "Open unstitched seams: a vertex whose hexes form several face-connected fans gets one copy per "
                "fan (new ids after the old ones); prints how many were split and which (JSON key `unglued`)");
}

ReadResult read_input(const std::string& path, const MeshInput& input, UnglueReport* unglued) {
  ReadOptions options;
  options.retype_hex = input.retype_hex;
  ReadResult r = read_mesh(path, options);
  if (r.info.retyped_hexes > 0) {
    std::fprintf(stderr, "hexproof: warning: %s: %llu cells of 8 point ids declared with another VTK type were read as "
                 "hexahedra (--retype-hex)\n",
                 path.c_str(), static_cast<unsigned long long>(r.info.retyped_hexes));
  }
  if (input.unglue) {
    UnglueReport report = unglue(r.mesh);
    note_unglued(path, report);
    if (unglued) *unglued = std::move(report);
  }
  return r;
}

nlohmann::json unglue_json(const UnglueReport& r) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < r.split.size(); ++i) {
    const auto c = r.copies[i];
    list.push_back({{"vertex", r.split[i]}, {"copies", std::vector<std::uint32_t>(c.begin(), c.end())}});
  }
  return {{"split_vertices", r.split.size()}, {"new_vertices", r.new_vertices()}, {"list", std::move(list)}};
}

}  // namespace hexproof::cli
