// hexproof survey PATH... -o DIR [--jobs N] [--timeout S] [--profile P] [--group REGEX]
// [--reports] [--explorer] [--emit parallel|slurm] [--no-tables]; hexproof survey --merge
// DIR... [-o OUT]: many meshes analysed one child process each, into the tables of [Xu18]
// Table 1 per group (docs/survey.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/output.h"
#include "cli/survey_emit.h"
#include "cli/survey_inputs.h"
#include "cli/survey_run.h"
#include "cli/survey_svg.h"
#include "cli/survey_tables.h"
#include "reference/io/atomic_file.h"
#include "reference/mesh/errors.h"

namespace hexproof::cli {

namespace fs = std::filesystem;

namespace {

struct SurveyArgs {
  std::vector<std::string> paths, merge;
  std::string out, profile = "paper", group, emit;
  double timeout = 0;
  int jobs = 1;
  long memory_limit = 0;
  bool reports = false, explorer = false, no_tables = false, quiet = false;
  bool jobs_given = false;
};

const char* const kTableFiles[] = {"survey.csv", "survey.md", "index.html", kComplexitySvg, kEffectivenessSvg};

// survey.csv, survey.md, the pictures and index.html. `prefix[i]` leads from DIR to the survey
// folder holding record i.
void write_tables(const std::vector<SurveyRecord>& records, const std::vector<std::string>& prefix,
                  const fs::path& out) {
  const std::vector<std::string> pictures = {kComplexitySvg, kEffectivenessSvg};
  io::make_output_folder(out);
  io::write_file_atomically(out / "survey.csv", survey_csv(records));
  io::write_file_atomically(out / kComplexitySvg, complexity_svg(records));
  io::write_file_atomically(out / kEffectivenessSvg, effectiveness_svg(records));
  io::write_file_atomically(out / "survey.md", survey_markdown(records, pictures));
  io::write_file_atomically(out / "index.html", survey_index_html(records, prefix, pictures));
}

std::vector<std::string> table_paths(const fs::path& out) {
  std::vector<std::string> p;
  for (const char* f : kTableFiles) p.push_back((out / f).string());
  return p;
}

// The options each per-mesh command of --emit repeats.
std::vector<std::string> passed_options(const SurveyArgs& a) {
  std::vector<std::string> p = {"--profile", a.profile};
  if (a.timeout > 0) p.insert(p.end(), {"--timeout", number_text(a.timeout)});
  if (!a.group.empty()) p.insert(p.end(), {"--group", a.group});
  if (a.memory_limit > 0) p.insert(p.end(), {"--memory-limit", std::to_string(a.memory_limit)});
  if (a.reports) p.push_back("--reports");
  if (a.explorer) p.push_back("--explorer");
  p.push_back("--quiet");
  return p;
}

int emit(const SurveyArgs& a, const std::vector<SurveyMesh>& meshes) {
  check_emittable(meshes);
  EmitOptions o;
  o.out = fs::absolute(a.out).lexically_normal();
  o.cwd = fs::current_path();
  std::error_code ec;
  o.exe = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) throw std::runtime_error("cannot find this program's own path (/proc/self/exe): " + ec.message());
  o.passed = passed_options(a);
  o.array_throttle = a.jobs_given ? a.jobs : 0;
  o.timeout_seconds = a.timeout;
  io::make_output_folder(o.out / "meshes");
  if (a.emit == "parallel") {
    const fs::path commands = o.out / "survey.commands";
    io::write_file_atomically(commands, parallel_commands(meshes, o));
    std::cout << "hexproof: wrote " << commands.string() << " (" << meshes.size()
              << " commands); run them with\n  parallel --joblog " << (o.out / "joblog").string() << " < "
              << commands.string() << "\nthen: hexproof survey --merge " << o.out.string() << "\n";
  } else {
    io::write_file_atomically(o.out / "survey.meshes", slurm_mesh_list(meshes));
    io::write_file_atomically(o.out / "survey.sbatch", slurm_script(meshes.size(), o));
    std::cout << "hexproof: wrote " << (o.out / "survey.sbatch").string() << " (array of " << meshes.size()
              << " tasks); submit it with\n  sbatch " << (o.out / "survey.sbatch").string()
              << "\nthen: hexproof survey --merge " << o.out.string() << "\n";
  }
  return 0;
}

int survey(const SurveyArgs& a) {
  const std::vector<std::string> files = expand_survey_paths(a.paths, a.out, a.no_tables);
  const std::vector<SurveyMesh> meshes = survey_meshes(files, a.group);
  if (!a.emit.empty()) return emit(a, meshes);
  refuse_outputs_over_inputs(files, table_paths(a.out));
  SurveyOptions o;
  o.out = a.out;
  o.exe = survey_executable();
  o.profile = a.profile;
  o.timeout_seconds = a.timeout;
  o.jobs = a.jobs;
  o.memory_limit_mib = a.memory_limit;
  o.reports = a.reports;
  o.explorer = a.explorer;
  o.progress = !a.quiet;
  const std::vector<SurveyRecord> records = run_survey(meshes, o);
  std::size_t failed = 0;
  for (const SurveyRecord& r : records) failed += r.failed();
  if (!a.no_tables) {
    write_tables(records, std::vector<std::string>(records.size()), a.out);
    if (!a.quiet)
      std::cout << "hexproof: surveyed " << records.size() << " meshes (" << failed << " not read) into "
                << (fs::path(a.out) / "survey.md").string() << "\n";
  }
  return failed == 0 ? 0 : 1;
}

// Every record under DIR/meshes/ of each DIR; for a file found in several, the last DIR's.
int merge(const SurveyArgs& a) {
  const fs::path out = a.out.empty() ? fs::path(a.merge.front()) : fs::path(a.out);
  std::map<std::string, std::pair<SurveyRecord, std::string>> by_file;
  for (const std::string& dir : a.merge) {
    const fs::path meshes = fs::path(dir) / "meshes";
    if (!fs::is_directory(meshes)) throw std::runtime_error(dir + ": not a survey folder (no meshes/ inside)");
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(meshes)) {
      const std::string name = e.path().filename().string();
      if (name.ends_with(".json") && !name.ends_with(".report.json")) found.push_back(e.path());
    }
    std::error_code ec;
    std::string prefix = fs::relative(fs::absolute(dir), fs::absolute(out), ec).generic_string();
    if (ec || prefix.empty() || prefix == ".") {
      prefix.clear();
    } else {
      prefix += '/';
    }
    for (const fs::path& p : found) {
      std::ifstream in(p);
      const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
      if (doc.is_discarded()) throw std::runtime_error(p.string() + ": not a JSON document");
      SurveyRecord r = record_from_json(doc, p.string());
      const std::string file = r.file;  // the key before the record is moved
      by_file[file] = {std::move(r), prefix};
    }
  }
  std::vector<SurveyRecord> records;
  std::vector<std::string> prefix;
  std::size_t failed = 0;
  for (auto& [file, entry] : by_file) {
    failed += entry.first.failed();
    records.push_back(std::move(entry.first));
    prefix.push_back(entry.second);
  }
  write_tables(records, prefix, out);
  if (!a.quiet)
    std::cout << "hexproof: merged " << records.size() << " meshes (" << failed << " not read) into "
              << (out / "survey.md").string() << "\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace

Command add_survey_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "survey",
      "Analyse many meshes, each in its own process, N at a time, into survey.csv, survey.md ([Xu18] Table 1 per "
      "group), SVG pictures and index.html; resumable; or emit the per-mesh commands for GNU parallel or Slurm and "
      "--merge their results (docs/survey.md)");
  auto a = std::make_shared<SurveyArgs>();
  cmd->add_option("paths", a->paths,
                  "Mesh files, folders (searched recursively for .mesh, .vtk, .vtu, .ovm, optionally .gz) or list "
                  "files (one path per line, relative to the list's folder)");
  cmd->add_option("-o,--out", a->out, "The survey folder: tables, pictures and meshes/ (one result per mesh)");
  auto* jobs = cmd->add_option("--jobs,-j", a->jobs, "Meshes analysed at once")
                   ->check(CLI::Range(1, 4096))
                   ->capture_default_str();
  cmd->add_option("--timeout", a->timeout,
                  "Seconds one mesh's analysis may take before its process group is killed (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option(
         "--memory-limit", a->memory_limit,
         "MiB of address space each analysis may use (0: no limit); beyond it the mesh is recorded as out of memory")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--profile", a->profile, "Definition profile of the matrix and metric: paper or xu2018-code")
      ->check(CLI::IsMember({"paper", "xu2018-code"}))
      ->capture_default_str();
  cmd->add_option("--group", a->group,
                  "Group meshes by this regular expression's first capture group (or whole match) in the path, "
                  "instead of by parent folder");
  cmd->add_flag("--reports", a->reports,
                "Also write each mesh's `analyze --out` folder (report.md, explorer.html, ParaView files) under "
                "meshes/, linked from index.html");
  cmd->add_flag("--explorer", a->explorer,
                "Also write each mesh's explorer page under meshes/, linked from index.html");
  cmd->add_option("--emit", a->emit,
                  "Do not analyse here: write DIR/survey.commands (parallel: one command per mesh for GNU parallel) "
                  "or DIR/survey.sbatch (slurm: a job array), then build the tables with --merge")
      ->check(CLI::IsMember({"parallel", "slurm"}));
  cmd->add_option("--merge", a->merge,
                  "Merge the per-mesh results of these survey folders (made anywhere) into the tables in -o (default: "
                  "the first folder)");
  cmd->add_flag("--no-tables", a->no_tables,
                "Write the per-mesh results only, not the tables (what the --emit commands run); every file PATH is "
                "taken as a mesh");
  cmd->add_flag("--quiet", a->quiet, "No progress line or summary");
  return {cmd, [a, jobs]() {
            a->jobs_given = jobs->count() > 0;
            if (!a->merge.empty()) {
              if (!a->paths.empty() || !a->emit.empty())
                throw UsageError("survey: --merge takes survey folders only, no PATH or --emit");
              return merge(*a);
            }
            if (a->paths.empty() || a->out.empty())
              throw UsageError("survey needs PATH... and -o DIR (or --merge DIR...)");
            return survey(*a);
          }};
}

}  // namespace hexproof::cli
