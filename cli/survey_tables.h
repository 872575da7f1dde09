// The survey's tables, made from the per-mesh records (sorted by file): DIR/survey.csv (one row
// per mesh), DIR/survey.md ([Xu18] Table 1 per group, then every failure with its reason) and
// DIR/index.html (every mesh with links to its report and explorer page). Same records, same
// bytes.
#pragma once

#include <string>
#include <vector>

#include "cli/survey_record.h"
#include "reference/io/xml_escape.h"

namespace hexproof::cli {

// The CSV header, the column names scripts rely on.
inline constexpr const char* kSurveyCsvHeader =
    "file,group,hexes,valid,exit_code,signal,status,reason,components,singular_curves,sheets,main_sheets,"
    "complexity_all,complexity_main,effectiveness,seconds,peak_memory_kib";

std::string survey_csv(const std::vector<SurveyRecord>& records);
// `pictures` are the SVG file names embedded under the summary.
std::string survey_markdown(const std::vector<SurveyRecord>& records, const std::vector<std::string>& pictures);
// `link_prefix` is prepended to each record's relative paths (the way from the page's folder to
// the survey folder that holds the record; "" for the page's own folder).
std::string survey_index_html(const std::vector<SurveyRecord>& records, const std::vector<std::string>& link_prefix,
                              const std::vector<std::string>& pictures);

using io::xml_escape;  // reference/io/xml_escape.h

// The groups of `records`, sorted, each once.
std::vector<std::string> survey_groups(const std::vector<SurveyRecord>& records);

}  // namespace hexproof::cli
