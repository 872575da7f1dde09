// hexproof generate KIND ... -o OUT: synthetic meshes. For now the structured grid; the other
// generators of the generator issue join here as they land.
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "generators/grid.h"
#include "reference/io/mesh_io.h"

namespace hexproof::cli {

Command add_generate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Generate a synthetic hex mesh");
  cmd->require_subcommand(1);
  auto* grid = cmd->add_subcommand("grid", "Structured box of NX x NY x NZ unit cubes");
  struct GridArgs {
    std::uint32_t nx = 1, ny = 1, nz = 1;
    std::string out;
  };
  auto args = std::make_shared<GridArgs>();
  grid->add_option("nx", args->nx, "Cells along x")->required()->check(CLI::Range(1u, 100000u));
  grid->add_option("ny", args->ny, "Cells along y")->required()->check(CLI::Range(1u, 100000u));
  grid->add_option("nz", args->nz, "Cells along z")->required()->check(CLI::Range(1u, 100000u));
  grid->add_option("-o,--output", args->out, "File to write (.mesh, .vtk, .vtu, + .gz)")->required();
  return {cmd, [args]() {
    format_from_name(args->out);
    const HexMesh m = make_grid(args->nx, args->ny, args->nz);
    write_mesh(m, args->out);
    std::fprintf(stderr, "hexproof: wrote %s (%zu vertices, %zu hexes)\n", args->out.c_str(), m.vertex_count(),
                 m.hex_count());
    return 0;
  }};
}

}  // namespace hexproof::cli
