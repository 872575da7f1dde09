#include "cli/survey_emit.h"

#include <cmath>
#include <stdexcept>

#include "properties/external_command.h"

namespace hexproof::cli {

namespace {

using properties::shell_quote;

std::string passed_options(const EmitOptions& o) {
  std::string s;
  for (const std::string& a : o.passed) s += " " + shell_quote(a);
  return s;
}

}  // namespace

void check_emittable(const std::vector<SurveyMesh>& meshes) {
  for (const SurveyMesh& m : meshes) {
    if (m.file.find_first_of("\n\r") != std::string::npos)
      throw std::runtime_error("cannot emit a command for a path holding a line break: " + m.file);
  }
}

std::string parallel_commands(const std::vector<SurveyMesh>& meshes, const EmitOptions& o) {
  const std::string head = "cd " + shell_quote(o.cwd.string()) + " && " + shell_quote(o.exe) + " survey --no-tables ";
  const std::string tail = " -o " + shell_quote(o.out.string()) + passed_options(o) + "\n";
  std::string s;
  for (const SurveyMesh& m : meshes) s.append(head).append(shell_quote(m.file)).append(tail);
  return s;
}

std::string slurm_mesh_list(const std::vector<SurveyMesh>& meshes) {
  std::string s;
  for (const SurveyMesh& m : meshes) s += m.file + "\n";
  return s;
}

std::string slurm_script(std::size_t mesh_count, const EmitOptions& o) {
  const std::string list = (o.out / "survey.meshes").string();
  std::string s = "#!/bin/bash\n# Written by `hexproof survey --emit slurm`: one array task per line of " + list +
                  ".\n# Submit with: sbatch " + shell_quote((o.out / "survey.sbatch").string()) +
                  "\n# then, when every task has ended: hexproof survey --merge " + shell_quote(o.out.string()) + "\n";
  s += "#SBATCH --job-name=hexproof-survey\n";
  s += "#SBATCH --array=0-" + std::to_string(mesh_count == 0 ? 0 : mesh_count - 1) +
       (o.array_throttle > 0 ? "%" + std::to_string(o.array_throttle) : "") + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --output=" + (o.out / "meshes" / "slurm-%A_%a.out").string() + "\n";
  if (o.timeout_seconds > 0) {
    // The analysis, the explorer page and a margin for starting and writing.
    const long minutes = static_cast<long>(std::ceil((2 * o.timeout_seconds + 60) / 60));
    s += "#SBATCH --time=" + std::to_string(minutes) + "\n";
  }
  s += "set -euo pipefail\ncd " + shell_quote(o.cwd.string()) + "\n";
  s += "mesh=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + shell_quote(list) + ")\n";
  s += "exec " + shell_quote(o.exe) + " survey --no-tables \"$mesh\" -o " + shell_quote(o.out.string()) +
       passed_options(o) + "\n";
  return s;
}

}  // namespace hexproof::cli
