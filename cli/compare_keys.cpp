#include "cli/compare_keys.h"

namespace hexproof::cli {

void add_key_options(CLI::App& cmd, std::vector<std::string>& keys, std::vector<std::string>& ignore) {
  cmd.add_option("--keys", keys,
                 "Compare only these keys (dotted paths such as singularities.curve_count, or a section such as "
                 "complexity); the other report must have them")
      ->delimiter(',');
  cmd.add_option("--ignore", ignore, "Never compare these keys (repeatable, or comma-separated)")->delimiter(',');
}

std::string not_compared_line(const std::vector<std::string>& not_compared) {
  if (not_compared.empty()) return {};
  std::string s = "not compared (absent from the other report):";
  for (const std::string& k : not_compared) s += " " + k;
  return s + "\n";
}

}  // namespace hexproof::cli
