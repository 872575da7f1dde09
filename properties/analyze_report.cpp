#include "properties/analyze_report.h"

#include "reference/analysis/analysis.h"
#include "reference/io/mesh_io.h"
#include "reference/report/analysis_report.h"

namespace hexproof::properties {

nlohmann::json analyze_report(const std::filesystem::path& path, const std::string& file, MetricProfile profile) {
  ReadResult r = read_mesh(path);
  AnalysisOptions options;  // analyze's defaults: 30 degrees, the file's tags when it has some
  options.profile = profile;
  nlohmann::json doc = analysis_json(analyze(std::move(r.mesh), options));
  doc["file"] = file;
  doc["format"] = r.info.format_detail.empty() ? format_name(r.info.format) : r.info.format_detail;
  return doc;
}

}  // namespace hexproof::properties
