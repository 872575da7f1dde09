#include "cli/analyzed_mesh.h"

#include "cli/exit_codes.h"
#include "cli/memory_limit.h"
#include "cli/validated_mesh.h"
#include "reference/report/analysis_report.h"
#include "validators/validate.h"

using namespace hexproof::validators;

namespace hexproof::cli {

nlohmann::json AnalyzedMesh::with_source(nlohmann::json doc) const {
  doc["file"] = path;
  doc["format"] = info.format_detail.empty() ? format_name(info.format) : info.format_detail;
  if (unglued) doc["unglued"] = unglue_json(*unglued);
  return doc;
}

std::string AnalyzedMesh::summary() const {
  if (analysis.analysed()) return "file: " + path + "\n" + analysis_summary(analysis);
  return "file: " + path + "\n" + refusal_line(analysis.refusal()) + format_summary(analysis.validation());
}

AnalysisOptions analysis_options(const std::string& profile, double angle_deg, bool no_tags) {
  AnalysisOptions options;
  options.profile = profile_from_name(profile);
  options.constraint_angle_deg = angle_deg;
  options.use_feature_tags = !no_tags;
  return options;
}

AnalyzedMesh read_and_analyze(const std::string& path, AnalysisOptions options, Progress& progress,
                              const MeshInput& input) {
  progress.begin("read " + path);
  std::optional<UnglueReport> unglued;
  if (input.unglue) unglued.emplace();
  ReadResult r = read_input(path, input, unglued ? &*unglued : nullptr);
  progress.end();
  require_hexes(path, r.mesh);
  if (keeps_freed_memory(r.mesh.hex_count())) keep_freed_memory();
  options.progress = [&progress](std::string_view stage, bool done) {
    if (done) progress.end();
    else progress.begin(std::string(stage));
  };
  options.stage_fraction = [&progress](double fraction) { progress.fraction(fraction); };
  Analysis an = analyze(std::move(r.mesh), options);
  return {path, r.info, std::move(an), std::move(unglued)};
}

}  // namespace hexproof::cli
