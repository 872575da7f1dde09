// hexproof compare REFERENCE.json OTHER.json [--tolerance T] [--keys K1,K2] [--ignore K]: do two
// structure reports agree, up to renumbering, on the keys the other report has? Exit 0 when they
// do, 1 when they do not, 2 when a file is unreadable.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/compare_keys.h"
#include "reference/mesh/errors.h"
#include "reference/report/compare_reports.h"

namespace hexproof::cli {
namespace {

nlohmann::json load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError::in_file(path, "cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError::at_byte(path, e.byte, "not valid JSON");
  }
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare",
                                 "Compare two JSON reports up to renumbering (curves by vertices, "
                                 "components by hexes, sheets by components, matrix through sheets)");
  struct Args {
    std::string reference, other;
    double tolerance = 1e-9;
    std::vector<std::string> keys, ignore;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("reference", a->reference, "The reference report (hexproof analyze --json)")->required();
  cmd->add_option("other", a->other, "The report to check, in the schema of docs/report.schema.json")->required();
  cmd->add_option("--tolerance", a->tolerance, "Relative tolerance on real numbers")->capture_default_str();
  add_key_options(*cmd, a->keys, a->ignore);
  return {cmd, [a]() {
            CompareOptions o;
            o.tolerance = a->tolerance;
            o.keys = a->keys;
            o.ignore = a->ignore;
            const ReportComparison c = compare_reports(load(a->reference), load(a->other), o);
            for (const std::string& d : c.differences) std::cout << "differs: " << d << "\n";
            std::cout << not_compared_line(c.not_compared);
            std::cout << (c.agree() ? "agree" : "DISAGREE") << " (" << c.compared << " items compared, "
                      << c.differences.size() << " differences)\n";
            return c.agree() ? 0 : 1;
          }};
}

}  // namespace hexproof::cli
