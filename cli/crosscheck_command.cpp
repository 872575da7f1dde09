// hexproof crosscheck: being written (placeholder so the command table links; replaced by its owner).
#include <cstdio>

#include "cli/commands.h"

namespace hexproof::cli {

Command add_crosscheck_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("crosscheck", "(not available yet)");
  cmd->allow_extras();
  return {cmd, []() {
            std::fprintf(stderr, "hexproof: crosscheck is not available in this build\n");
            return 2;
          }};
}

}  // namespace hexproof::cli
