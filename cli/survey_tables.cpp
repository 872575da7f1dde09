#include "cli/survey_tables.h"

#include <cstdio>
#include <set>

namespace hexproof::cli {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

template <class T>
std::string text(const std::optional<T>& v) {
  if (!v) return "";
  if constexpr (std::is_same_v<T, bool>) {
    return *v ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    return number_text(*v);
  } else {
    return std::to_string(*v);
  }
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string percent(const std::optional<double>& v) { return v ? fixed(100 * *v, 2) + "%" : "-"; }
std::string two(const std::optional<double>& v) { return v ? fixed(*v, 2) : "-"; }
std::string count(const std::optional<long long>& v) { return v ? std::to_string(*v) : "-"; }

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

// One group's table in the layout of [Xu18] Table 1: main sheets, all sheets, effectiveness.
std::string group_table(const std::vector<SurveyRecord>& records, const std::string& group) {
  std::string s =
      "| model | hexes | main #sheets | main \\|\\|M\\|\\|_F | all #sheets | all \\|\\|M\\|\\|_F | effectiveness |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  double eff_sum = 0;
  std::size_t analysed = 0, failed = 0;
  for (const SurveyRecord& r : records) {
    if (r.group != group) continue;
    if (!r.effectiveness) {
      ++failed;
      continue;
    }
    s += "| " + md_cell(r.file) + " | " + count(r.hexes) + " | " + count(r.main_sheets) + " | " +
         two(r.complexity_main) + " | " + count(r.sheets) + " | " + two(r.complexity_all) + " | " +
         percent(r.effectiveness) + " |\n";
    eff_sum += *r.effectiveness;
    ++analysed;
  }
  if (analysed == 0) s.clear();
  if (analysed > 0)
    s += "\nMean effectiveness " + fixed(100 * eff_sum / static_cast<double>(analysed), 2) + "% over " +
         std::to_string(analysed) + " analysed meshes";
  else
    s += "No mesh of this group was analysed";
  s += failed ? "; " + std::to_string(failed) + " not analysed (see below).\n" : ".\n";
  return s;
}

}  // namespace


std::vector<std::string> survey_groups(const std::vector<SurveyRecord>& records) {
  std::set<std::string> groups;
  for (const SurveyRecord& r : records) groups.insert(r.group);
  return {groups.begin(), groups.end()};
}

std::string survey_csv(const std::vector<SurveyRecord>& records) {
  std::string s = std::string(kSurveyCsvHeader) + "\n";
  for (const SurveyRecord& r : records) {
    const std::string fields[] = {csv_field(r.file),
                                  csv_field(r.group),
                                  text(r.hexes),
                                  text(r.valid),
                                  text(r.exit_code),
                                  r.signal,
                                  csv_field(r.status),
                                  csv_field(r.reason),
                                  text(r.components),
                                  text(r.singular_curves),
                                  text(r.sheets),
                                  text(r.main_sheets),
                                  text(r.complexity_all),
                                  text(r.complexity_main),
                                  text(r.effectiveness),
                                  fixed(r.seconds, 3),
                                  std::to_string(r.peak_memory_kib)};
    std::string line;
    for (const std::string& f : fields) line += (line.empty() ? "" : ",") + f;
    s += line + "\n";
  }
  return s;
}

std::string survey_markdown(const std::vector<SurveyRecord>& records, const std::vector<std::string>& pictures) {
  std::size_t failed = 0, invalid = 0;
  for (const SurveyRecord& r : records) {
    failed += r.failed();
    invalid += !r.failed() && r.exit_code && *r.exit_code != 0;
  }
  std::string s = "# Survey of " + std::to_string(records.size()) + " meshes\n\n" +
                  std::to_string(records.size() - failed - invalid) + " valid, " + std::to_string(invalid) +
                  " invalid or refused (exit 1 or 3), " + std::to_string(failed) +
                  " not read (crash, timeout, unreadable, ...). Per group, the layout of [Xu18] Table 1: the main "
                  "sheets' count and complexity ||M||_F, all base-complex sheets' count and complexity, and the "
                  "effectiveness (main over all). Every number is in survey.csv.\n\n";
  for (const std::string& p : pictures) s.append("![").append(p).append("](").append(p).append(")\n\n");
  for (const std::string& g : survey_groups(records))
    s.append("## ").append(md_cell(g)).append("\n\n").append(group_table(records, g)).append("\n");
  std::string rows;
  for (const SurveyRecord& r : records) {
    if (r.effectiveness) continue;
    rows += "| " + md_cell(r.file) + " | " + md_cell(r.group) + " | " + md_cell(r.status) + " | " + md_cell(r.reason) +
            " |\n";
  }
  if (!rows.empty()) s += "## Not analysed\n\n| file | group | status | reason |\n|---|---|---|---|\n" + rows;
  return s;
}

std::string survey_index_html(const std::vector<SurveyRecord>& records, const std::vector<std::string>& link_prefix,
                              const std::vector<std::string>& pictures) {
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>hexproof survey</title>\n"
      "<style>body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}td.n{text-align:right}"
      ".failed{background:#fde8e8}</style>\n</head>\n<body>\n<h1>hexproof survey: " +
      std::to_string(records.size()) +
      " meshes</h1>\n<p>Tables: <a href=\"survey.md\">survey.md</a>, <a href=\"survey.csv\">survey.csv</a>.</p>\n";
  for (const std::string& p : pictures) s += "<img src=\"" + xml_escape(p) + "\" alt=\"" + xml_escape(p) + "\">\n";
  s += "<table>\n<tr><th>file</th><th>group</th><th>status</th><th>hexes</th><th>main sheets</th><th>||M||_F "
       "main</th><th>||M||_F all</th><th>effectiveness</th><th>pages</th></tr>\n";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const SurveyRecord& r = records[i];
    auto link = [&](const std::string& rel, const char* label) {
      return rel.empty() ? std::string() : "<a href=\"" + xml_escape(link_prefix[i] + rel) + "\">" + label + "</a> ";
    };
    s += std::string(r.failed() ? "<tr class=\"failed\">" : "<tr>") + "<td>" + xml_escape(r.file) + "</td><td>" +
         xml_escape(r.group) + "</td><td title=\"" + xml_escape(r.reason) + "\">" + xml_escape(r.status) +
         "</td><td class=\"n\">" + count(r.hexes) + "</td><td class=\"n\">" + count(r.main_sheets) +
         "</td><td class=\"n\">" + two(r.complexity_main) + "</td><td class=\"n\">" + two(r.complexity_all) +
         "</td><td class=\"n\">" + percent(r.effectiveness) + "</td><td>" + link(r.report_md, "report") +
         link(r.explorer, "explorer") + link(r.report_json, "JSON") + "</td></tr>\n";
  }
  return s + "</table>\n</body>\n</html>\n";
}

}  // namespace hexproof::cli
