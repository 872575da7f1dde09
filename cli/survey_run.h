// Running a survey on one machine: every mesh analysed by its own child process (this
// hexproof binary, `analyze MESH --json ... --no-lists`), N at a time, each killed with its
// whole process group after the timeout; a result is written atomically under DIR/meshes/ as
// soon as its child ends, and a mesh whose result is newer than the mesh (same profile, same
// extra pages) is not analysed again.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli/survey_inputs.h"
#include "cli/survey_record.h"

namespace hexproof::cli {

struct SurveyOptions {
  std::filesystem::path out;  // DIR
  std::string exe;            // the program run per mesh (this binary, or HEXPROOF_SURVEY_EXE)
  std::string profile = "paper";
  double timeout_seconds = 0;  // 0: none
  int jobs = 1;
  long memory_limit_mib = 0;  // 0: none
  bool reports = false;       // analyze --out per mesh (report.md, explorer.html, ParaView files)
  bool explorer = false;      // the explorer page per mesh (hexproof explore)
  bool progress = true;       // the progress line on stderr
};

// The path of a mesh's result, DIR/meshes/<key>.json.
std::filesystem::path record_path(const std::filesystem::path& out, const std::string& key);

// Analyses the meshes not yet done and returns every mesh's record, in the order of `meshes`.
// Throws std::runtime_error when DIR/meshes cannot be created or a result cannot be written.
std::vector<SurveyRecord> run_survey(const std::vector<SurveyMesh>& meshes, const SurveyOptions& options);

// The program a survey runs per mesh: HEXPROOF_SURVEY_EXE when set (a test stand-in, or another
// build of hexproof), else this process's own executable (/proc/self/exe resolved).
std::string survey_executable();

}  // namespace hexproof::cli
