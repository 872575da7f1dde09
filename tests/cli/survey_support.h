// Reading what `hexproof survey` wrote, for the survey tests: survey.csv as rows of named
// fields, and the check that a row holds the same numbers as `hexproof analyze` on its file.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/run_hexproof.h"

namespace hexproof::testing {

using CsvRow = std::map<std::string, std::string>;

// RFC 4180 fields: quoted fields may hold commas, quotes ("") and line breaks.
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      rows.back().push_back(field);
      field.clear();
    } else if (c == '\n') {
      rows.back().push_back(field);
      field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
  }
  if (!field.empty() || !rows.back().empty()) rows.back().push_back(field);
  if (rows.back().empty()) rows.pop_back();
  (void)any;
  return rows;
}

// The rows of a survey.csv keyed by their `file`, each a map from column name to field.
inline std::map<std::string, CsvRow> survey_rows(const std::string& csv_text) {
  const auto rows = parse_csv(csv_text);
  std::map<std::string, CsvRow> out;
  if (rows.empty()) return out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].size(), rows[0].size()) << "row " << r << " of\n" << csv_text;
    CsvRow row;
    for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c) row[rows[0][c]] = rows[r][c];
    out[row["file"]] = row;
  }
  return out;
}

// The CSV field as a double (NaN when empty): the survey writes the shortest text that reads
// back as the report's double, so the two compare equal exactly.
inline double csv_number(const std::string& field) { return field.empty() ? std::nan("") : std::stod(field); }

// Expects the row to hold the numbers of `report` (a `hexproof analyze --json` document) and
// the exit code `exit_code`.
inline void expect_row_matches_report(const CsvRow& row, const nlohmann::json& report, int exit_code) {
  const std::string& f = row.at("file");
  EXPECT_EQ(row.at("exit_code"), std::to_string(exit_code)) << f;
  EXPECT_EQ(row.at("hexes"), std::to_string(report["mesh"]["hexes"].get<long long>())) << f;
  EXPECT_EQ(row.at("valid"), report["valid"].get<bool>() ? "true" : "false") << f;
  if (!report["analysis"]["done"].get<bool>()) {
    EXPECT_EQ(row.at("reason"), report["analysis"]["reason"].get<std::string>()) << f;
    EXPECT_EQ(row.at("sheets"), "") << f;
    return;
  }
  EXPECT_EQ(row.at("components"), report["base_complex"]["components"].dump()) << f;
  EXPECT_EQ(row.at("singular_curves"), report["singularities"]["curve_count"].dump()) << f;
  EXPECT_EQ(row.at("sheets"), report["sheets"]["count"].dump()) << f;
  EXPECT_EQ(row.at("main_sheets"), report["main_sheets"]["count"].dump()) << f;
  EXPECT_EQ(csv_number(row.at("complexity_all")), report["complexity"]["all"].get<double>()) << f;
  EXPECT_EQ(csv_number(row.at("complexity_main")), report["complexity"]["main"].get<double>()) << f;
  EXPECT_EQ(csv_number(row.at("effectiveness")), report["complexity"]["effectiveness"].get<double>()) << f;
}

// `hexproof analyze FILE --json - --no-lists EXTRA`: its report and exit code.
inline std::pair<nlohmann::json, int> analyze_report(const std::string& file, const std::string& extra = "") {
  const CliRun r = run_hexproof("analyze '" + file + "' --json - --no-lists " + extra, false);
  return {nlohmann::json::parse(r.output, nullptr, false), r.exit_code};
}

}  // namespace hexproof::testing
