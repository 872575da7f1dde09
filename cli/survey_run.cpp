#include "cli/survey_run.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <thread>

#include "cli/survey_progress.h"
#include "reference/io/atomic_file.h"

namespace hexproof::cli {

namespace fs = std::filesystem;
using properties::ChildOptions;
using properties::ChildOutcome;
using properties::ChildProcess;

fs::path record_path(const fs::path& out, const std::string& key) { return out / "meshes" / (key + ".json"); }

std::string survey_executable() {
  const char* env = std::getenv("HEXPROOF_SURVEY_EXE");
  if (env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : self.string();
}

namespace {

// The record of a mesh done by an earlier run, when it is still good: newer than the mesh,
// made with the same profile and with the pages asked for now.
std::optional<SurveyRecord> earlier_record(const SurveyMesh& m, const SurveyOptions& o) {
  const fs::path rp = record_path(o.out, m.key);
  std::error_code ec;
  const auto record_time = fs::last_write_time(rp, ec);
  if (ec) return std::nullopt;
  const auto mesh_time = fs::last_write_time(m.file, ec);
  if (ec || record_time <= mesh_time) return std::nullopt;
  std::ifstream in(rp);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded()) return std::nullopt;
  SurveyRecord r;
  try {
    r = record_from_json(doc, rp.string());
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
  if (r.file != m.file || r.profile != o.profile) return std::nullopt;
  const bool read = !r.failed();
  if (read && o.reports && r.report_md.empty()) return std::nullopt;
  if (read && (o.explorer || o.reports) && r.explorer.empty()) return std::nullopt;
  r.group = m.group;  // --group may have changed; the analysis has not
  return r;
}

// Worker threads per child: the machine's cores shared among the jobs, unless the user set
// HEXPROOF_THREADS (which the children inherit).
std::string threads_per_child(int jobs) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return std::to_string(std::max(1u, cores / static_cast<unsigned>(std::max(1, jobs))));
}

struct Step {
  std::vector<std::string> argv;
  fs::path log;
};

// The child commands of one mesh: the analysis, then (for --explorer alone) the explorer page.
std::vector<Step> steps_of(const SurveyMesh& m, const SurveyOptions& o) {
  const fs::path meshes = o.out / "meshes";
  std::vector<std::string> analyze = {
      o.exe,        "analyze",   m.file,   "--json", (meshes / (m.key + ".report.json")).string(),
      "--no-lists", "--profile", o.profile};
  if (o.reports) analyze.insert(analyze.end(), {"--out", (meshes / m.key).string()});
  const char* env = std::getenv("HEXPROOF_THREADS");
  if (env == nullptr || *env == '\0') analyze.insert(analyze.end(), {"--threads", threads_per_child(o.jobs)});
  std::vector<Step> steps = {{analyze, meshes / (m.key + ".log")}};
  if (o.explorer && !o.reports) {
    steps.push_back(
        {{o.exe, "explore", m.file, "-o", (meshes / (m.key + ".explorer.html")).string(), "--profile", o.profile},
         meshes / (m.key + ".explore.log")});
  }
  return steps;
}

struct Running {
  std::size_t index;
  std::vector<Step> steps;
  std::size_t step = 0;
  std::unique_ptr<ChildProcess> child;
  SurveyRecord record;
};

void start_step(Running& r, const SurveyOptions& o) {
  ChildOptions options;
  options.memory_limit_mib = o.memory_limit_mib;
  r.child = std::make_unique<ChildProcess>(r.steps[r.step].argv, r.steps[r.step].log, options);
}

// Removes a report left by an earlier run, so that a child that dies before writing one is
// not credited with the old numbers.
void remove_stale(const fs::path& p, const std::string& mesh) {
  io::refuse_same_file(mesh, p);
  std::error_code ec;
  fs::remove(p, ec);
}

// Handles the end of the running step; true when the mesh is done.
bool step_ended(Running& r, const ChildOutcome& outcome, const SurveyMesh& m, const SurveyOptions& o) {
  const fs::path meshes = o.out / "meshes";
  if (r.step == 0) {
    const fs::path report = meshes / (m.key + ".report.json");
    fill_record(r.record, outcome, report, r.steps[0].log, o.timeout_seconds);
    if (fs::exists(report)) r.record.report_json = "meshes/" + m.key + ".report.json";
    if (o.reports && fs::exists(meshes / m.key / "report.md")) r.record.report_md = "meshes/" + m.key + "/report.md";
    if (o.reports && fs::exists(meshes / m.key / "explorer.html"))
      r.record.explorer = "meshes/" + m.key + "/explorer.html";
    const bool read = !r.record.failed();
    if (r.steps.size() == 1 || !read) return true;
  } else if (outcome.started && !outcome.timed_out && outcome.signal == 0 && outcome.exit_code == 0) {
    r.record.explorer = "meshes/" + m.key + ".explorer.html";
  }
  if (++r.step == r.steps.size()) return true;
  start_step(r, o);
  return false;
}

void write_record(const SurveyRecord& r, const SurveyOptions& o) {
  io::write_file_atomically(record_path(o.out, r.key), to_json(r).dump(2) + "\n");
}

}  // namespace

std::vector<SurveyRecord> run_survey(const std::vector<SurveyMesh>& meshes, const SurveyOptions& o) {
  io::make_output_folder(o.out / "meshes");
  std::vector<std::optional<SurveyRecord>> records(meshes.size());
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    records[i] = earlier_record(meshes[i], o);
    if (!records[i]) pending.push_back(i);
  }
  // Largest files first, so that a long analysis does not start last and leave the others idle.
  auto size_of = [&](std::size_t i) {
    std::error_code ec;
    const auto s = fs::file_size(meshes[i].file, ec);
    return ec ? std::uintmax_t{0} : s;
  };
  std::stable_sort(pending.begin(), pending.end(),
                   [&](std::size_t a, std::size_t b) { return size_of(a) > size_of(b); });
  std::reverse(pending.begin(), pending.end());  // taken from the back
  SurveyProgress progress(o.progress, meshes.size(), meshes.size() - pending.size());
  std::vector<Running> running;
  auto nap = std::chrono::milliseconds(1);
  while (!pending.empty() || !running.empty()) {
    while (!pending.empty() && running.size() < static_cast<std::size_t>(std::max(1, o.jobs))) {
      const std::size_t i = pending.back();
      pending.pop_back();
      Running r{i, steps_of(meshes[i], o), 0, nullptr, {}};
      r.record.file = meshes[i].file;
      r.record.group = meshes[i].group;
      r.record.key = meshes[i].key;
      r.record.profile = o.profile;
      remove_stale(o.out / "meshes" / (meshes[i].key + ".report.json"), meshes[i].file);
      start_step(r, o);
      running.push_back(std::move(r));
    }
    bool any = false;
    for (std::size_t k = 0; k < running.size();) {
      Running& r = running[k];
      const std::optional<ChildOutcome> outcome = r.child->poll(o.timeout_seconds);
      if (!outcome || !step_ended(r, *outcome, meshes[r.index], o)) {
        ++k;
        continue;
      }
      any = true;
      write_record(r.record, o);
      progress.finished(r.record.failed(), r.record.file);
      records[r.index] = std::move(r.record);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
    }
    nap = any ? std::chrono::milliseconds(1) : std::min(nap * 2, std::chrono::milliseconds(25));
    if (!running.empty()) std::this_thread::sleep_for(nap);
  }
  progress.close();
  std::vector<SurveyRecord> out;
  out.reserve(records.size());
  for (auto& r : records) out.push_back(std::move(*r));
  return out;
}

}  // namespace hexproof::cli
