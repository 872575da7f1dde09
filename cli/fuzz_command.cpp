// hexproof fuzz --mesher 'CMD {in} {out}' --input hex|surface [--cases N] [--seed S] [--out DIR]
// [--timeout SEC]: feeds generated inputs to a meshing tool and validates every output
// (properties/fuzz.h). Exit 0 without findings, 1 with findings (each kept in DIR), 2 on bad
// usage. A crash, non-zero exit or timeout of the tool is a finding, not an error.
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "cli/commands.h"
#include "properties/fuzz.h"

namespace hexproof::cli {

Command add_fuzz_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "fuzz", "Feed generated hex meshes or closed surfaces to a meshing tool and validate every output it writes");
  struct Args {
    std::string mesher, input, out = "fuzz-out", output_format = "mesh", surface_format = "stl";
    std::size_t max_shrink_runs = 100;
    std::size_t cases = 50;
    std::uint64_t seed = 1;
    double timeout = 60;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--mesher", a->mesher,
                  "The tool's command; {in} becomes the input file and {out} the hex mesh file it must write")
      ->required();
  cmd->add_option("--input", a->input,
                  "hex: hex meshes (.mesh) for mesh-improvement tools; surface: closed "
                  "triangle surfaces (--surface-format) for meshers")
      ->required()
      ->check(CLI::IsMember({"hex", "surface"}));
  cmd->add_option("--cases", a->cases, "Inputs to try")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the generated inputs")->capture_default_str();
  cmd->add_option("--out", a->out, "Folder for the findings")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "Seconds per run of the tool")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--output-format", a->output_format, "Format the tool writes ({out}'s extension)")
      ->check(CLI::IsMember({"mesh", "vtk", "vtu", "ovm"}))
      ->capture_default_str();
  cmd->add_option("--surface-format", a->surface_format, "Format of the surfaces given to the tool ({in}'s extension)")
      ->check(CLI::IsMember({"off", "stl", "obj", "mesh"}))
      ->capture_default_str();
  cmd->add_option("--max-shrink-runs", a->max_shrink_runs, "Runs of the tool spent on shrinking one finding")
      ->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "Print the summary only");
  return {cmd, [a]() {
            properties::FuzzOptions o;
            o.mesher = a->mesher;
            o.input = a->input == "hex" ? properties::FuzzInput::kHex : properties::FuzzInput::kSurface;
            o.cases = a->cases;
            o.seed = a->seed;
            o.out_dir = a->out;
            o.timeout_seconds = a->timeout;
            o.out_extension = "." + a->output_format;
            if (o.input == properties::FuzzInput::kSurface) o.in_extension = "." + a->surface_format;
            o.max_shrink_runs = a->max_shrink_runs;
            if (!a->quiet) o.progress = [](const std::string& line) { std::cout << line << std::endl; };
            properties::FuzzResult r;
            try {
              r = properties::run_fuzz(o);
            } catch (const std::invalid_argument& e) {
              std::fprintf(stderr, "hexproof fuzz: %s\n", e.what());
              return 2;
            }
            std::map<std::string, std::size_t> kinds;
            for (const auto& f : r.findings) ++kinds[f.kind];
            std::cout << "fuzz: " << r.cases_run << " cases, " << r.findings.size() << " findings";
            for (const auto& [kind, n] : kinds)
              std::cout << (kinds.begin()->first == kind ? " (" : ", ") << n << " " << kind;
            std::cout << (kinds.empty() ? "" : ")") << "\n";
            if (!r.findings.empty()) std::cout << "  kept in " << a->out << " (findings.tsv lists them)\n";
            return r.findings.empty() ? 0 : 1;
          }};
}

}  // namespace hexproof::cli
