// hexproof crosscheck --impl 'CMD {mesh} {out}' [--cases N] [--seed S] [--out DIR]
// [--timeout SEC]: runs another implementation on generated meshes, compares its JSON with the
// reference report and shrinks the first disagreement (properties/crosscheck.h). Exit 0 when
// every case agrees, 1 when a disagreement was found (and written), 2 on bad usage.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/compare_keys.h"
#include "properties/crosscheck.h"
#include "reference/mesh/errors.h"

namespace hexproof::cli {
namespace {

// The parsed options of one crosscheck run.
struct Args {
  std::string impl, out = "crosscheck-out", profile = "paper", format = "mesh";
  std::size_t cases = 50;
  std::uint64_t seed = 1;
  double timeout = 60, tolerance = 1e-9;
  bool quiet = false;
  std::vector<std::string> keys, ignore;
  std::string explained;
  bool keep_going = false;
  std::size_t max_shrink_runs = 400;
};

void add_crosscheck_options(CLI::App* cmd, Args& a) {
  cmd->add_option("--impl", a.impl,
                  "The other tool's command; {mesh} becomes the mesh file and {out} the JSON file it must write")
      ->required();
  cmd->add_option("--cases", a.cases, "Meshes to try")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", a.seed, "Seed of the generated meshes")->capture_default_str();
  cmd->add_option("--out", a.out, "Folder for the shrunk disagreement")->capture_default_str();
  cmd->add_option("--timeout", a.timeout, "Seconds per run of the other tool")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--tolerance", a.tolerance, "Relative tolerance on real numbers")->capture_default_str();
  cmd->add_option("--profile", a.profile, "Profile of the reference report: paper or xu2018-code")
      ->check(CLI::IsMember({"paper", "xu2018-code"}))
      ->capture_default_str();
  cmd->add_option("--format", a.format, "Format of the mesh handed to the tool")
      ->check(CLI::IsMember({"mesh", "vtk", "vtu"}))
      ->capture_default_str();
  cmd->add_flag("--quiet", a.quiet, "Print the summary only");
  add_key_options(*cmd, a.keys, a.ignore);
  cmd->add_option("--explained", a.explained,
                  "Known differences: a TSV of key, rule (any, other>reference, ...) and reason; a case whose every "
                  "difference a row explains agrees")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-shrink-runs", a.max_shrink_runs, "Runs of the tool spent on shrinking one disagreement")
      ->capture_default_str();
  cmd->add_flag("--keep-going", a.keep_going,
                "Run every case; group disagreements by the keys that differ and shrink one case per group");
}

properties::CrosscheckOptions crosscheck_options(const Args& a) {
  properties::CrosscheckOptions o;
  o.impl = a.impl;
  o.cases = a.cases;
  o.seed = a.seed;
  o.out_dir = a.out;
  o.timeout_seconds = a.timeout;
  o.tolerance = a.tolerance;
  o.keys = a.keys;
  o.ignore = a.ignore;
  o.profile = profile_from_name(a.profile);
  o.mesh_extension = "." + a.format;
  o.keep_going = a.keep_going;
  o.max_shrink_runs = a.max_shrink_runs;
  if (!a.quiet) o.progress = [](const std::string& line) { std::cout << line << std::endl; };
  return o;
}

// The summary, and for each group of disagreements where it was shrunk to and written.
int print_crosscheck_result(const properties::CrosscheckResult& r, bool keep_going) {
  const std::string explained =
      r.explained_cases ? " (" + std::to_string(r.explained_cases) + " with explained differences only)" : "";
  if (!r.disagreement) {
    std::cout << "crosscheck: all " << r.cases_run << " cases agree" << explained << "\n";
    return 0;
  }
  for (const properties::CrosscheckGroup& g : r.groups) {
    std::cout << "crosscheck: DISAGREEMENT (" << properties::outcome_name(g.outcome.kind) << ") at case "
              << g.cases.front() << ": " << properties::describe(g.first) << " (" << g.first_hexes
              << " hexes)\n";
    if (g.cases.size() > 1) std::cout << "  " << g.cases.size() << " cases differ in the same keys\n";
    std::cout << "  shrunk to " << properties::describe(g.shrunk);
    if (g.dropped_hexes) std::cout << ", " << g.dropped_hexes << " hexes dropped";
    std::cout << " (" << g.shrunk_hexes << " hexes)\n";
    for (const std::string& d : g.outcome.differences) std::cout << "  differs: " << d << "\n";
    std::cout << "  written to " << g.case_dir.string() << "\n";
  }
  if (keep_going)
    std::cout << "crosscheck: " << r.cases_run << " cases, " << r.groups.size()
              << " group(s) of disagreements" << explained << "\n";
  return 1;
}

int run_crosscheck_command(const Args& a) {
  properties::CrosscheckOptions o = crosscheck_options(a);
  properties::CrosscheckResult r;
  try {
    if (!a.explained.empty()) o.explained = properties::read_explained(a.explained);
    r = properties::run_crosscheck(o);
  } catch (const ParseError& e) {  // the --explained file
    std::fprintf(stderr, "hexproof crosscheck: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "hexproof crosscheck: %s\n", e.what());
    return 2;
  }
  return print_crosscheck_result(r, o.keep_going);
}

}  // namespace

Command add_crosscheck_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "crosscheck",
      "Run another implementation on generated meshes, compare its report with hexproof's and shrink the first "
      "disagreement to the smallest disagreeing mesh");
  auto a = std::make_shared<Args>();
  add_crosscheck_options(cmd, *a);
  return {cmd, [a]() { return run_crosscheck_command(*a); }};
}

}  // namespace hexproof::cli
