// hexproof generate KIND ... -o OUT: synthetic meshes and sheet operations on a mesh. Each kind
// registers its own options and run function (generate_kinds.h) around a library function of
// generators/; the same arguments give the same bytes.
#include <vector>

#include "cli/commands.h"
#include "cli/generate_kinds.h"

namespace hexproof::cli {

Command add_generate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Generate a synthetic hex mesh, or apply a sheet operation to one");
  cmd->require_subcommand(1);
  const std::vector<Command> kinds = {
      generate::add_grid(*cmd),    generate::add_polycube(*cmd), generate::add_tetsplit(*cmd),
      generate::add_octree(*cmd),  generate::add_sweep(*cmd),    generate::add_pillow(*cmd),
      generate::add_graft(*cmd),   generate::add_cut(*cmd),      generate::add_dice(*cmd),
      generate::add_extract(*cmd), generate::add_relabel(*cmd),  generate::add_perturb(*cmd),
      generate::add_mirror(*cmd),
  };
  return {cmd, [kinds] {
            for (const Command& kind : kinds) {
              if (kind.app->parsed()) return kind.run();
            }
            return 0;  // unreachable: require_subcommand(1)
          }};
}

}  // namespace hexproof::cli
