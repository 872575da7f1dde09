#include "cli/mesh_input.h"

#include <cstdio>

namespace hexproof::cli {

void add_mesh_input_options(CLI::App* cmd, MeshInput& input) {
  cmd->add_flag("--retype-hex", input.retype_hex,
                "Legacy VTK: read cells of 8 point ids as hexahedra whatever their declared type (files that "
                "type hexahedra as tetrahedra, 10); prints how many were retyped");
}

ReadResult read_input(const std::string& path, const MeshInput& input) {
  ReadOptions options;
  options.retype_hex = input.retype_hex;
  ReadResult r = read_mesh(path, options);
  if (r.info.retyped_hexes > 0) {
    std::fprintf(stderr, "hexproof: warning: %s: %llu cells of 8 point ids declared with another VTK type were read as "
                 "hexahedra (--retype-hex)\n",
                 path.c_str(), static_cast<unsigned long long>(r.info.retyped_hexes));
  }
  return r;
}

}  // namespace hexproof::cli
