// A guard against an option swallowing the next option as its value.
#pragma once

#include <CLI/CLI.hpp>

namespace hexproof::cli {

// CLI11 takes the word after an option that needs a value whatever it looks like, so
// `analyze M --json --progress` would write the report to a file named "--progress" and never
// print the progress. After every command is registered, this refuses, on every option of `app`
// and its subcommands that takes a value, a value spelled like a long option ("--word"). A single
// "-" (stdout) and negative numbers still pass; `--json=--odd-name` is refused too, on purpose.
void refuse_options_as_values(CLI::App& app);

}  // namespace hexproof::cli
