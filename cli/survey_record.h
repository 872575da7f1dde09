// One mesh's survey result, DIR/meshes/<key>.json: how its analysis ended (exit code, signal,
// status word, reason), the numbers of [Xu18] Table 1 and the other survey columns taken from
// the child's JSON report, and the time and peak memory the child used.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "properties/child_process.h"

namespace hexproof::cli {

struct SurveyRecord {
  std::string file, group, key, profile;
  std::optional<int> exit_code;  // none when a signal or the timeout ended the child
  std::string signal;            // "SIGSEGV", ...; empty when it exited
  std::string status;            // "valid", "invalid", "unreadable", "crash", "timeout", "out of memory", ...
  std::string reason;            // why it is not valid, from the report or the child's last message
  std::optional<long long> hexes, components, singular_curves, sheets, main_sheets;
  std::optional<bool> valid;
  std::optional<double> complexity_all, complexity_main, effectiveness;
  double seconds = 0;
  long peak_memory_kib = 0;
  // Files of this mesh, relative to the survey folder ("" when not written).
  std::string report_json, report_md, explorer;

  // Whether the child ended without reading the mesh (crash, timeout, unreadable, ...): an
  // invalid mesh (exit 1) is a result, not a failure.
  bool failed() const { return !exit_code || !mesh_was_read(*exit_code); }
};

nlohmann::json to_json(const SurveyRecord& r);
// Throws std::runtime_error naming `where` when a key is missing or of the wrong type.
SurveyRecord record_from_json(const nlohmann::json& doc, const std::string& where);

// The record of a finished child: its outcome, the report it wrote (`report`, absent or
// unreadable when it failed) and its log, whose last "hexproof:" message gives the reason of a
// failure. `timeout_seconds` is the limit named in a timeout's reason.
void fill_record(SurveyRecord& r, const properties::ChildOutcome& outcome, const std::filesystem::path& report,
                 const std::filesystem::path& log, double timeout_seconds);

// Shortest round-trip text of a double (the JSON report's digits).
std::string number_text(double v);

}  // namespace hexproof::cli
