#include "properties/crosscheck.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "properties/analyze_report.h"
#include "properties/external_command.h"
#include "properties/mesh_shrink.h"
#include "properties/reference_report.h"
#include "reference/io/atomic_file.h"
#include "reference/io/mesh_io.h"
#include "reference/report/compare_reports.h"

using namespace hexproof::generators;

namespace hexproof::properties {
namespace fs = std::filesystem;
namespace {

std::string key_of(const std::string& difference) { return difference.substr(0, difference.find(':')); }

struct Run {
  CaseOutcome outcome;
  HexMesh mesh;
  nlohmann::json reference;
  std::string other_text;  // the other tool's output file, as written
  std::string log;
};

void write_text(const fs::path& p, const std::string& text) { io::write_file_atomically(p, text); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Run run_mesh(const CrosscheckOptions& o, HexMesh mesh, const fs::path& work) {
  Run r;
  r.mesh = std::move(mesh);
  r.reference = reference_report(r.mesh, o.profile);
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path mesh_path = work / ("mesh" + o.mesh_extension), out_path = work / "other.json",
                 log_path = work / "impl.log";
  write_mesh(r.mesh, mesh_path);
  const std::string cmd =
      fill_command(o.impl, {{"mesh", mesh_path.string()}, {"out", out_path.string()}}, {"mesh", "out"});
  const CommandResult c = run_command(cmd, o.timeout_seconds, log_path);
  r.outcome.status = c.status();
  r.log = read_text(log_path);
  if (c.timed_out) {
    r.outcome.kind = CaseOutcome::Kind::kTimeout;
    r.outcome.differences = {"the other tool " + c.status()};
    return r;
  }
  if (!c.succeeded()) {
    r.outcome.kind = CaseOutcome::Kind::kFailed;
    r.outcome.differences = {"the other tool ended with " + c.status()};
    return r;
  }
  r.other_text = read_text(out_path);
  nlohmann::json other;
  try {
    other = nlohmann::json::parse(r.other_text);
  } catch (const nlohmann::json::exception& e) {
    r.outcome.kind = CaseOutcome::Kind::kBadOutput;
    r.outcome.differences = {std::string("its output is not JSON: ") + e.what()};
    return r;
  }
  CompareOptions co;
  co.tolerance = o.tolerance;
  co.keys = o.keys;
  co.ignore = o.ignore;
  const ReportComparison cmp = compare_reports(r.reference, other, co);
  r.outcome.not_compared = cmp.not_compared;
  for (const ReportDifference& d : cmp.items)
    (explanation_of(o.explained, d) ? r.outcome.explained : r.outcome.differences).push_back(d.line());
  if (!r.outcome.differences.empty()) r.outcome.kind = CaseOutcome::Kind::kDisagree;
  return r;
}

Run run_case(const CrosscheckOptions& o, const MeshRecipe& recipe, const fs::path& work) {
  return run_mesh(o, build_mesh(recipe), work);
}

void write_case(const CrosscheckOptions& o, const CrosscheckResult& res, const CrosscheckGroup& g, const Run& run,
                const fs::path& dir) {
  fs::create_directories(dir);
  const std::string mesh_name = "mesh" + o.mesh_extension;
  write_mesh(run.mesh, dir / mesh_name);
  // What `hexproof analyze mesh.mesh --json -` writes there, read back from the file as it would be.
  write_text(dir / "reference.json", analyze_report(dir / mesh_name, mesh_name, o.profile).dump(2) + "\n");
  if (!run.other_text.empty()) write_text(dir / "other.json", run.other_text);
  write_text(dir / "impl.log", run.log);
  const std::string profile_flag =
      o.profile == MetricProfile::kPaper ? "" : std::string(" --profile ") + profile_name(o.profile);
  std::ostringstream md;
  md << "# crosscheck: " << outcome_name(run.outcome.kind) << "\n\n"
     << "Command: `" << o.impl << "`  \nSeed " << o.seed << ", " << res.cases_run << " case(s) run, profile "
     << profile_name(o.profile) << ".\n\n"
     << "First disagreeing mesh (case " << g.cases.front() << ", " << g.first_hexes << " hexes): `" << describe(g.first)
     << "`\n\n"
     << "Shrunk in " << g.shrink_steps << " step(s) (" << g.shrink_runs << " runs) to " << g.shrunk_hexes << " hexes: `"
     << describe(g.shrunk) << "`"
     << (g.dropped_hexes ? ", then " + std::to_string(g.dropped_hexes) + " hexes dropped from its mesh" : "") << "\n\n"
     << "The other tool: " << run.outcome.status << "\n\n## What differs\n\n";
  for (const std::string& d : run.outcome.differences) md << "- " << d << "\n";
  if (!run.outcome.explained.empty()) md << "\nExplained (--explained), not counted:\n\n";
  for (const std::string& d : run.outcome.explained) md << "- " << d << "\n";
  if (g.cases.size() > 1) {
    md << "\nThe same keys differ in " << g.cases.size() << " cases:";
    for (std::size_t c : g.cases) md << " " << c;
    md << ".\n";
  }
  md << "\n## Files\n\n- `mesh" << o.mesh_extension << "`: the shrunk mesh\n"
     << "- `reference.json`: `hexproof analyze mesh" << o.mesh_extension << " --json -" << profile_flag << "` on it\n"
     << "- `other.json`: what the other tool wrote (absent when it wrote nothing)\n"
     << "- `impl.log`: its standard output and error\n\n"
     << "Reproduce: `hexproof analyze mesh" << o.mesh_extension << " --json reference.json" << profile_flag
     << "`, run the tool, then `hexproof compare reference.json other.json`.\n";
  write_text(dir / "README.md", md.str());
  nlohmann::json summary = {{"outcome", outcome_name(run.outcome.kind)},
                            {"status", run.outcome.status},
                            {"differences", run.outcome.differences},
                            {"explained", run.outcome.explained},
                            {"group_keys", g.keys},
                            {"cases", g.cases},
                            {"seed", o.seed},
                            {"cases_run", res.cases_run},
                            {"first_recipe", describe(g.first)},
                            {"first_hexes", g.first_hexes},
                            {"shrunk_recipe", describe(g.shrunk)},
                            {"shrunk_hexes", g.shrunk_hexes},
                            {"dropped_hexes", g.dropped_hexes},
                            {"shrink_steps", g.shrink_steps},
                            {"shrink_runs", g.shrink_runs}};
  write_text(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace

const char* outcome_name(CaseOutcome::Kind k) {
  switch (k) {
    case CaseOutcome::Kind::kAgree:
      return "agree";
    case CaseOutcome::Kind::kDisagree:
      return "disagree";
    case CaseOutcome::Kind::kFailed:
      return "failed";
    case CaseOutcome::Kind::kTimeout:
      return "timeout";
    case CaseOutcome::Kind::kBadOutput:
      return "bad output";
  }
  return "?";
}

bool CaseOutcome::same_failure(const CaseOutcome& other) const {
  if (kind != other.kind) return false;
  if (kind == Kind::kFailed) return status == other.status;  // the same exit status or signal
  if (kind != Kind::kDisagree) return true;
  for (const std::string& a : differences) {
    for (const std::string& b : other.differences) {
      if (key_of(a) == key_of(b)) return true;
    }
  }
  return false;
}

std::vector<MeshRecipe> crosscheck_featured_cases() {
  std::vector<MeshRecipe> out(5);
  out[0].base = BaseKind::kRevolve;  // 3-step ring, quarter turn, one hex pillowed: 9 hexes
  out[0].size[1] = 3;
  out[0].size[2] = 1;
  out[0].ops = {MeshOp{OpKind::kPillowSubset, 0, 0}};
  out[1].base = out[2].base = BaseKind::kPolycube;
  out[1].voxels = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}};
  out[2].voxels = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  out[2].ops = {MeshOp{OpKind::kPillowAll, 0, 0}};
  out[3].size[0] = out[3].size[1] = out[3].size[2] = 2;
  // A one-layer 3-fan, jittered and renumbered (3 hexes): the ends of its valence-3 edge are
  // singular only by the one-irregular-edge rule, and its worst scaled-Jacobian term is corner
  // 7 of one hex alone (seeds picked for that, CrosscheckFeatured.* checks it), so a corner
  // dropped from the minimum shows; later rounds' relabelling moves that corner.
  out[4].base = BaseKind::kFan;
  out[4].size[0] = 3;
  out[4].ops = {MeshOp{OpKind::kPerturb, 38, 0}, MeshOp{OpKind::kRelabel, 2, 0}};
  return out;
}

MeshRecipe crosscheck_recipe(std::uint64_t seed, std::size_t index, std::size_t cases) {
  SplitMix64 rng(seed * 0x9E3779B97F4A7C15ull + index);
  if (index % 5 == 4) {
    const std::vector<MeshRecipe> featured = crosscheck_featured_cases();
    const std::size_t round = index / 5;
    MeshRecipe r = featured[round % featured.size()];
    // Later rounds renumber the same meshes, so that each round is a new case.
    if (round >= featured.size()) r.ops.push_back(MeshOp{OpKind::kRelabel, rng.below(1000), 0});
    return r;
  }
  RecipeLimits limits;
  limits.scale = cases <= 1 ? 1.0 : 0.1 + 0.9 * static_cast<double>(index) / static_cast<double>(cases - 1);
  return random_recipe(rng, limits);
}

namespace {

// Disagreements with the same signature are one group: the sorted differing keys, or the
// kind of failure (with the exit status for a failed run).
std::vector<std::string> group_keys(const CaseOutcome& c) {
  if (c.kind != CaseOutcome::Kind::kDisagree)
    return {std::string(outcome_name(c.kind)) + (c.kind == CaseOutcome::Kind::kFailed ? " (" + c.status + ")" : "")};
  std::vector<std::string> keys;
  for (const std::string& d : c.differences) keys.push_back(key_of(d));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

using Say = std::function<void(const std::string&)>;

// Greedy delta reduction of the recipe: take the first simpler recipe that fails the same way, repeat.
void shrink_recipe(const CrosscheckOptions& o, CrosscheckGroup& g, Run& run, const fs::path& work, const Say& say) {
  const CaseOutcome target = run.outcome;
  bool progressed = true;
  while (progressed && g.shrink_runs < o.max_shrink_runs) {
    progressed = false;
    for (const MeshRecipe& c : simpler_recipes(g.shrunk)) {
      if (g.shrink_runs >= o.max_shrink_runs) break;
      ++g.shrink_runs;
      Run attempt = run_case(o, c, work);
      if (!attempt.outcome.same_failure(target)) continue;
      g.shrunk = c;
      g.shrunk_hexes = attempt.mesh.hex_count();
      run = std::move(attempt);
      ++g.shrink_steps;
      progressed = true;
      say("  shrunk to " + describe(c) + " (" + std::to_string(g.shrunk_hexes) + " hexes)");
      break;
    }
  }
}

// Then the mesh itself: drop hexes while the mesh stays fair and the failure stays the same.
void shrink_mesh(const CrosscheckOptions& o, CrosscheckGroup& g, Run& run, const fs::path& work, const Say& say) {
  if (g.shrink_runs >= o.max_shrink_runs || run.mesh.hex_count() < 2) return;
  const CaseOutcome target = run.outcome;
  std::optional<Run> best;
  const HexShrinkResult r = shrink_hexes(
      run.mesh,
      [&](const HexMesh& m) {
        Run attempt = run_mesh(o, m, work);
        if (!attempt.outcome.same_failure(target)) return false;
        best = std::move(attempt);
        return true;
      },
      o.max_shrink_runs - g.shrink_runs);
  g.shrink_runs += r.runs;
  if (!best) return;
  run = std::move(*best);
  g.dropped_hexes = r.dropped;
  g.shrunk_hexes = run.mesh.hex_count();
  say("  dropped " + std::to_string(r.dropped) + " hexes: " + std::to_string(g.shrunk_hexes) + " hexes left");
}

void note_not_compared(CrosscheckResult& res, const Run& run, const Say& say) {
  if (!res.not_compared.empty() || run.outcome.not_compared.empty()) return;
  res.not_compared = run.outcome.not_compared;
  std::string keys;
  for (const std::string& k : res.not_compared) keys += " " + k;
  say("  not compared (absent from the other report):" + keys);
}

}  // namespace

CrosscheckResult run_crosscheck(const CrosscheckOptions& o) {
  fill_command(o.impl, {}, {"mesh", "out"});  // placeholders present, or throw before any work
  const Say say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  const fs::path work = fs::temp_directory_path() / ("hexproof-crosscheck-" + std::to_string(getpid()));
  CrosscheckResult res;
  std::vector<Run> shrunk_runs;  // one per group, written once every case has run
  for (std::size_t i = 0; i < o.cases; ++i) {
    const MeshRecipe recipe = crosscheck_recipe(o.seed, i, o.cases);
    Run run = run_case(o, recipe, work);
    ++res.cases_run;
    const bool explained = run.outcome.kind == CaseOutcome::Kind::kAgree && !run.outcome.explained.empty();
    say("case " + std::to_string(i + 1) + "/" + std::to_string(o.cases) + ": " + describe(recipe) + " (" +
        std::to_string(run.mesh.hex_count()) + " hexes): " + outcome_name(run.outcome.kind) +
        (explained ? " (" + std::to_string(run.outcome.explained.size()) + " explained differences)" : ""));
    res.explained_cases += explained;
    note_not_compared(res, run, say);
    if (run.outcome.kind == CaseOutcome::Kind::kAgree) continue;
    for (const std::string& d : run.outcome.differences) say("  " + d);
    res.disagreement = true;
    const std::vector<std::string> keys = group_keys(run.outcome);
    auto known = std::find_if(res.groups.begin(), res.groups.end(), [&](const auto& g) { return g.keys == keys; });
    if (known != res.groups.end()) {
      known->cases.push_back(i + 1);
      say("  same keys as case " + std::to_string(known->cases.front()) + ": not shrunk again");
    } else {
      CrosscheckGroup& g = res.groups.emplace_back();
      g.keys = keys;
      g.cases = {i + 1};
      g.first = g.shrunk = recipe;
      g.first_hexes = g.shrunk_hexes = run.mesh.hex_count();
      shrink_recipe(o, g, run, work, say);
      shrink_mesh(o, g, run, work, say);
      g.outcome = run.outcome;
      g.case_dir = o.out_dir / ("case-" + std::to_string(i + 1));
      shrunk_runs.push_back(std::move(run));
    }
    if (!o.keep_going) break;
  }
  for (std::size_t k = 0; k < res.groups.size(); ++k) {
    const CrosscheckGroup& g = res.groups[k];
    write_case(o, res, g, shrunk_runs[k], g.case_dir);
    say("smallest disagreeing mesh (" + std::to_string(g.shrunk_hexes) + " hexes) written to " + g.case_dir.string());
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  return res;
}

}  // namespace hexproof::properties
