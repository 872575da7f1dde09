// The `hexproof` subcommands. Each registers itself on the CLI11 app and returns the exit
// code from its run function (cli/exit_codes.h: 0 success / valid, 1 mesh read but invalid,
// 2 unreadable input or bad usage, 3 read but not analysable, 4 internal error; exceptions are
// mapped to codes in cli/error_exit.h).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace hexproof::cli {

// A registered subcommand and what it runs once parsing succeeded.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command add_analyze_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_convert_command(CLI::App& app);
Command add_generate_command(CLI::App& app);
Command add_constraints_command(CLI::App& app);
Command add_crosscheck_command(CLI::App& app);
Command add_fuzz_command(CLI::App& app);
Command add_explore_command(CLI::App& app);
Command add_tour_command(CLI::App& app);
Command add_survey_command(CLI::App& app);

}  // namespace hexproof::cli
