#include "properties/crosscheck_explained.h"

#include <fstream>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::properties {
namespace {

const char* const kRules[] = {"any", "other>reference", "other<reference", "other>=reference", "other<=reference"};

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == '\t') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

bool ExplainedDifference::explains(const ReportDifference& d) const {
  if (!key_selected(d.key, key)) return false;
  if (rule == "any") return true;
  if (!d.reference || !d.other) return false;  // a list difference: only "any" explains it
  const double r = *d.reference, o = *d.other;
  if (rule == "other>reference") return o > r;
  if (rule == "other<reference") return o < r;
  if (rule == "other>=reference") return o >= r;
  if (rule == "other<=reference") return o <= r;
  return false;
}

std::vector<ExplainedDifference> read_explained(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError::in_file(path.string(), "cannot open");
  std::vector<ExplainedDifference> rows;
  std::string line;
  bool header = true;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split_tabs(line);
    if (header) {
      if (f.size() < 2 || f[0] != "key" || f[1] != "rule")
        throw ParseError::at_line(path.string(), n, "the header must be key<TAB>rule<TAB>reason");
      header = false;
      continue;
    }
    if (f.size() < 2 || f[0].empty()) throw ParseError::at_line(path.string(), n, "expected key<TAB>rule<TAB>reason");
    bool known = false;
    for (const char* r : kRules) known |= f[1] == r;
    if (!known)
      throw ParseError::at_line(path.string(), n,
                                "unknown rule '" + f[1] +
                                    "' (any, other>reference, other<reference, other>=reference, other<=reference)");
    rows.push_back({f[0], f[1], f.size() > 2 ? f[2] : ""});
  }
  if (header) throw ParseError::in_file(path.string(), "no header line key<TAB>rule<TAB>reason");
  return rows;
}

const ExplainedDifference* explanation_of(const std::vector<ExplainedDifference>& rows, const ReportDifference& d) {
  for (const ExplainedDifference& row : rows)
    if (row.explains(d)) return &row;
  return nullptr;
}

}  // namespace hexproof::properties
