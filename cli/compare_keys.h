// The key selection options that `hexproof compare` and `hexproof crosscheck` share (--keys,
// --ignore; reference/report/compare_reports.h says what a key selects) and the line naming the
// reference keys that were not compared.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "reference/report/compare_reports.h"

namespace hexproof::cli {

void add_key_options(CLI::App& cmd, std::vector<std::string>& keys, std::vector<std::string>& ignore);

// "not compared (absent from the other report): a b c", or nothing when every key was.
std::string not_compared_line(const std::vector<std::string>& not_compared);

}  // namespace hexproof::cli
