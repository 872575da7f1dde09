// `hexproof crosscheck`: another implementation of the structure analysis run on generated
// meshes and compared with the reference report (reference/report/compare_reports.h). The
// first disagreement is shrunk (fewer operations, smaller sizes, fewer voxels: the recipe's
// simpler_recipes, greedily, keeping a candidate when it disagrees in the same way; then fewer
// hexes of that mesh, properties/mesh_shrink.h) and the smallest disagreeing mesh is written with both reports, the
// other tool's log and a README.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "properties/crosscheck_explained.h"
#include "properties/mesh_recipe.h"
#include "reference/matrix/complexity_matrix.h"

namespace hexproof::properties {

struct CrosscheckOptions {
  std::string impl;  // command with {mesh} and {out}
  std::size_t cases = 50;
  std::uint64_t seed = 1;
  std::filesystem::path out_dir = "crosscheck-out";
  double timeout_seconds = 60;
  double tolerance = 1e-9;
  std::vector<std::string> keys, ignore;  // as for compare_reports (CompareOptions)
  MetricProfile profile = MetricProfile::kPaper;
  std::string mesh_extension = ".mesh";              // the format handed to the other tool
  std::size_t max_shrink_runs = 400;                 // other-tool runs spent on shrinking one group at most
  std::vector<ExplainedDifference> explained;        // known differences (--explained)
  bool keep_going = false;                           // run every case, shrink one per group
  std::function<void(const std::string&)> progress;  // one line per event, for people
};

// How one run of the other tool went against the reference.
struct CaseOutcome {
  enum class Kind { kAgree, kDisagree, kFailed, kTimeout, kBadOutput };
  Kind kind = Kind::kAgree;
  std::vector<std::string> differences;   // kDisagree: compare_reports' list; otherwise the reason
  std::string status;                     // the command's status line
  std::vector<std::string> not_compared;  // reference keys the other's report lacked
  std::vector<std::string> explained;     // differences that --explained rows explain (not counted)
  // The same kind, and for kDisagree at least one differing key in common with `other`.
  bool same_failure(const CaseOutcome& other) const;
};
const char* outcome_name(CaseOutcome::Kind k);

// Disagreements with the same differing keys (or the same kind of failure), shrunk once.
struct CrosscheckGroup {
  std::vector<std::string> keys;
  std::vector<std::size_t> cases;  // 1-based, the first one shrunk
  MeshRecipe first;                // the first disagreeing recipe
  MeshRecipe shrunk;               // the smallest one that disagrees the same way
  std::size_t first_hexes = 0, shrunk_hexes = 0;
  std::size_t dropped_hexes = 0;  // from the shrunk recipe's mesh (properties/mesh_shrink.h)
  std::size_t shrink_runs = 0, shrink_steps = 0;
  CaseOutcome outcome;             // of the shrunk mesh
  std::filesystem::path case_dir;  // where it was written
};

struct CrosscheckResult {
  std::size_t cases_run = 0;
  bool disagreement = false;
  std::size_t explained_cases = 0;        // cases whose every difference was explained
  std::vector<std::string> not_compared;  // the first case's reference keys the other lacked
  std::vector<CrosscheckGroup> groups;    // one without --keep-going
};

// The recipe of case `index` for `seed` (sizes grow with the index, as RapidCheck's do).
MeshRecipe crosscheck_recipe(std::uint64_t seed, std::size_t index, std::size_t cases);
// The small meshes every fifth case is drawn from (cases 5, 10, ...), in turn: features the
// random draw rarely gives, so a short run still meets them (a base-complex sheet crossing
// itself in one component, main-sheet ties, a pillowed concave edge, an interior vertex, a
// curve ending at a vertex with one irregular edge and one worst scaled-Jacobian corner).
std::vector<MeshRecipe> crosscheck_featured_cases();

// Throws UsageError when the command lacks {mesh} or {out}; every failure of the
// other tool (exit status, signal, timeout, unreadable output) is an outcome, not an error.
CrosscheckResult run_crosscheck(const CrosscheckOptions& options);

}  // namespace hexproof::properties
