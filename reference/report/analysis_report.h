// The whole report of one Analysis: the JSON document `hexproof analyze --json` writes
// (docs/report.schema.json) and the summary lines it prints. Each section holds what its stage
// computed; sections of stages that were not run are left out.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reference/analysis/analysis.h"
#include "reference/report/json_stream.h"

namespace hexproof {

// The `analysis.seams` object of a refused report: counts and lists of the seam edges and vertices.
nlohmann::json seams_json(const SeamReport& seams);

// Any Analysis, refused or not: a refused one gives the validation sections and
// `analysis: {done: false, reason}`. With `lists` false only counts and per-sheet summaries are
// written. `file` and `format` are the caller's to add (an Analysis does not know where its
// mesh came from). With `deferred`, the large lists are placeholders that write_json_stream
// fills in (`a` must outlive that).
nlohmann::json analysis_json(const Analysis& a, bool lists = true, DeferredJson* deferred = nullptr);

// The text `hexproof analyze` prints after the "file:" line: the mesh line, then the summary
// of every stage that was computed.
std::string analysis_summary(const Analysis& a);

}  // namespace hexproof
