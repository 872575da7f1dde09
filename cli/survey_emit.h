// A survey spread over an existing batch engine instead of run here: `--emit parallel` writes
// DIR/survey.commands, one shell command per mesh for GNU parallel; `--emit slurm` writes
// DIR/survey.meshes (one mesh per line) and DIR/survey.sbatch, a Slurm job array with one task
// per line. Each command is `hexproof survey --no-tables MESH -o DIR ...`: it analyses one mesh
// in a child exactly as a local survey does and writes its result under DIR/meshes/;
// `hexproof survey --merge DIR` then makes the tables.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli/survey_inputs.h"

namespace hexproof::cli {

struct EmitOptions {
  std::filesystem::path out;        // DIR, absolute
  std::filesystem::path cwd;        // where relative mesh paths are resolved, absolute
  std::string exe;                  // this hexproof, absolute
  std::vector<std::string> passed;  // the options every per-mesh command repeats (--profile, ...)
  int array_throttle = 0;           // Slurm: at most this many tasks at once (0: no limit)
  double timeout_seconds = 0;       // Slurm: the task's time limit is derived from it
};

// The text of DIR/survey.commands.
std::string parallel_commands(const std::vector<SurveyMesh>& meshes, const EmitOptions& o);
// The text of DIR/survey.meshes and of DIR/survey.sbatch.
std::string slurm_mesh_list(const std::vector<SurveyMesh>& meshes);
std::string slurm_script(std::size_t mesh_count, const EmitOptions& o);

// Throws std::runtime_error naming a mesh path that a line-based list cannot carry (a newline).
void check_emittable(const std::vector<SurveyMesh>& meshes);

}  // namespace hexproof::cli
