// hexproof convert IN OUT: any readable format to .mesh, .vtk (binary) or .vtu, each + .gz.
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/mesh_input.h"
#include "cli/output.h"
#include "reference/io/mesh_io.h"

namespace hexproof::cli {

Command add_convert_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("convert",
                                 "Convert a hex mesh between formats (.mesh, .vtk, .vtu, .ovm in; "
                                 ".mesh, .vtk, .vtu out; any + .gz)");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto input = std::make_shared<MeshInput>();
  cmd->add_option("input", *in, "Mesh to read")->required();
  cmd->add_option("output", *out, "File to write; the format follows its extension")->required();
  add_mesh_input_options(cmd, *input);
  return {cmd, [in, out, input]() {
            writable_format_from_name(*out);  // refuse an unknown output extension before reading anything
            refuse_outputs_over_inputs({*in}, {*out});
            const ReadResult r = read_input(*in, *input);
            write_mesh(r.mesh, *out);
            std::fprintf(stderr, "hexproof: wrote %s (%zu vertices, %zu hexes)\n", out->c_str(), r.mesh.vertex_count(),
                         r.mesh.hex_count());
            return 0;
          }};
}

}  // namespace hexproof::cli
