#include "cli/survey_record.h"

#include <signal.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cli/exit_codes.h"
#include "properties/external_command.h"

namespace hexproof::cli {

namespace fs = std::filesystem;
using nlohmann::json;

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

template <class T>
json optional_json(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

template <class T>
std::optional<T> optional_from(const json& doc, const char* key) {
  if (!doc.contains(key) || doc[key].is_null()) return std::nullopt;
  return doc[key].get<T>();
}

// The last line the child printed that starts with "hexproof", without that prefix.
std::string last_message(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.starts_with("hexproof")) last = line;
  }
  for (const char* prefix : {"hexproof: error: ", "hexproof: "}) {
    if (last.starts_with(prefix)) return last.substr(std::string(prefix).size());
  }
  return last;
}

// The numbers of the child's report, when it wrote one.
void read_report(SurveyRecord& r, const fs::path& report) {
  std::ifstream in(report);
  if (!in) return;
  const json doc = json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return;
  if (doc.contains("mesh")) r.hexes = doc["mesh"].value("hexes", 0LL);
  if (doc.contains("valid")) r.valid = doc["valid"].get<bool>();
  const json& analysis = doc.value("analysis", json::object());
  if (!analysis.value("done", false)) {
    r.reason = analysis.value("reason", std::string());
    return;
  }
  r.components = doc["base_complex"]["components"].get<long long>();
  r.singular_curves = doc["singularities"]["curve_count"].get<long long>();
  r.sheets = doc["sheets"]["count"].get<long long>();
  r.main_sheets = doc["main_sheets"]["count"].get<long long>();
  r.complexity_all = doc["complexity"]["all"].get<double>();
  r.complexity_main = doc["complexity"]["main"].get<double>();
  r.effectiveness = doc["complexity"]["effectiveness"].get<double>();
  if (!r.valid.value_or(true)) {
    std::string failed;
    for (const json& c : doc.value("failed_checks", json::array()))
      failed += (failed.empty() ? "" : ", ") + c.get<std::string>();
    r.reason = "failed checks: " + failed;
  }
}

}  // namespace

void fill_record(SurveyRecord& r, const properties::ChildOutcome& outcome, const fs::path& report, const fs::path& log,
                 double timeout_seconds) {
  r.seconds = outcome.seconds;
  r.peak_memory_kib = outcome.peak_memory_kib;
  if (outcome.timed_out) {
    r.status = "timeout";
    r.signal = "SIGKILL";
    r.reason = "timed out after " + number_text(timeout_seconds) + " s";
    return;
  }
  if (outcome.signal != 0) {
    r.status = "crash";
    r.signal = properties::signal_name(outcome.signal);
    r.reason = "killed by signal " + std::to_string(outcome.signal) + " (" + r.signal + ")";
    // The kernel's out-of-memory killer ends a process with SIGKILL.
    if (outcome.signal == SIGKILL) r.reason += ", perhaps by the out-of-memory killer";
    return;
  }
  if (!outcome.started) {
    r.status = "could not start";
    r.reason = outcome.start_error.empty() ? "the analysis could not be started" : outcome.start_error;
    return;
  }
  if (!outcome.wait_error.empty()) {
    r.status = "status lost";
    r.reason = "its status was lost (wait4: " + outcome.wait_error + ")";
    return;
  }
  r.exit_code = outcome.exit_code;
  r.status = exit_code_meaning(outcome.exit_code);
  try {
    read_report(r, report);
  } catch (const json::exception& e) {
    r.reason = "the report " + report.string() + " lacks a key: " + e.what();
  }
  if (outcome.exit_code == kExitSuccess) return;
  const std::string message = last_message(log);
  if (message.find("out of memory") != std::string::npos) r.status = "out of memory";
  if (r.reason.empty()) r.reason = message.empty() ? r.status : message;
}

json to_json(const SurveyRecord& r) {
  return {{"file", r.file},
          {"group", r.group},
          {"key", r.key},
          {"profile", r.profile},
          {"exit_code", optional_json(r.exit_code)},
          {"signal", r.signal},
          {"status", r.status},
          {"reason", r.reason},
          {"hexes", optional_json(r.hexes)},
          {"valid", optional_json(r.valid)},
          {"components", optional_json(r.components)},
          {"singular_curves", optional_json(r.singular_curves)},
          {"sheets", optional_json(r.sheets)},
          {"main_sheets", optional_json(r.main_sheets)},
          {"complexity_all", optional_json(r.complexity_all)},
          {"complexity_main", optional_json(r.complexity_main)},
          {"effectiveness", optional_json(r.effectiveness)},
          {"seconds", r.seconds},
          {"peak_memory_kib", r.peak_memory_kib},
          {"report_json", r.report_json},
          {"report_md", r.report_md},
          {"explorer", r.explorer}};
}

SurveyRecord record_from_json(const json& doc, const std::string& where) {
  try {
    SurveyRecord r;
    r.file = doc.at("file").get<std::string>();
    r.group = doc.at("group").get<std::string>();
    r.key = doc.at("key").get<std::string>();
    r.profile = doc.at("profile").get<std::string>();
    r.exit_code = optional_from<int>(doc, "exit_code");
    r.signal = doc.at("signal").get<std::string>();
    r.status = doc.at("status").get<std::string>();
    r.reason = doc.at("reason").get<std::string>();
    r.hexes = optional_from<long long>(doc, "hexes");
    r.valid = optional_from<bool>(doc, "valid");
    r.components = optional_from<long long>(doc, "components");
    r.singular_curves = optional_from<long long>(doc, "singular_curves");
    r.sheets = optional_from<long long>(doc, "sheets");
    r.main_sheets = optional_from<long long>(doc, "main_sheets");
    r.complexity_all = optional_from<double>(doc, "complexity_all");
    r.complexity_main = optional_from<double>(doc, "complexity_main");
    r.effectiveness = optional_from<double>(doc, "effectiveness");
    r.seconds = doc.at("seconds").get<double>();
    r.peak_memory_kib = doc.at("peak_memory_kib").get<long>();
    r.report_json = doc.at("report_json").get<std::string>();
    r.report_md = doc.at("report_md").get<std::string>();
    r.explorer = doc.at("explorer").get<std::string>();
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(where + ": not a survey result: " + e.what());
  }
}

}  // namespace hexproof::cli
