// hexproof: analyse and verify the structure of hexahedral meshes.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "reference/mesh/errors.h"

namespace {
constexpr int kExitInvalid = 1;
constexpr int kExitUnreadable = 2;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hexproof: analyse hexahedral meshes and check them against the constraints every "
      "valid hex mesh satisfies.\nExit codes: 0 valid / success, 1 mesh read but invalid, "
      "2 unreadable input or bad usage."};
  app.set_version_flag("--version", "hexproof 0.1.0");
  app.require_subcommand(1);
  const hexproof::cli::Command commands[] = {
      hexproof::cli::add_analyze_command(app),
      hexproof::cli::add_validate_command(app),
      hexproof::cli::add_convert_command(app),
      hexproof::cli::add_compare_command(app),
      hexproof::cli::add_generate_command(app),
      hexproof::cli::add_constraints_command(app),
      hexproof::cli::add_crosscheck_command(app),
      hexproof::cli::add_fuzz_command(app),
      hexproof::cli::add_explore_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUnreadable;
  }

  try {
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const hexproof::ParseError& e) {
    std::fprintf(stderr, "hexproof: error: %s\n", e.what());
    return kExitUnreadable;
  } catch (const hexproof::InvalidMeshError& e) {
    std::fprintf(stderr, "hexproof: invalid mesh: %s\n", e.what());
    return kExitInvalid;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "hexproof: error: out of memory\n");
    return kExitUnreadable;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexproof: error: %s\n", e.what());
    return kExitUnreadable;
  }
  return kExitUnreadable;
}
