#include "cli/survey_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/survey_tables.h"

namespace hexproof::cli {

namespace {

constexpr double kWidth = 720, kHeight = 420, kLeft = 70, kRight = 200, kTop = 40, kBottom = 60;
constexpr double kPlotW = kWidth - kLeft - kRight, kPlotH = kHeight - kTop - kBottom;

// Colour-blind-safe palette (Okabe-Ito), repeated past eight groups.
const char* colour(std::size_t group) {
  static const char* const kColours[] = {"#0072B2", "#E69F00", "#009E73", "#CC79A7",
                                         "#D55E00", "#56B4E9", "#F0E442", "#000000"};
  return kColours[group % 8];
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string header(const std::string& title) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(kHeight) +
         "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) + "\" font-family=\"sans-serif\" font-size=\"12\">\n" +
         "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" + num(kWidth / 2) +
         "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" + xml_escape(title) + "</text>\n" + "<rect x=\"" +
         num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(kPlotW) + "\" height=\"" + num(kPlotH) +
         "\" fill=\"none\" stroke=\"#444\"/>\n";
}

std::string text_at(double x, double y, const std::string& s, const char* anchor, const char* extra = "") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\"" + extra + ">" +
         xml_escape(s) + "</text>\n";
}

std::string legend(const std::vector<std::string>& groups) {
  std::string s;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double y = kTop + 10 + 18 * static_cast<double>(g);
    s +=
        "<circle cx=\"" + num(kWidth - kRight + 16) + "\" cy=\"" + num(y) + "\" r=\"5\" fill=\"" + colour(g) + "\"/>\n";
    s += text_at(kWidth - kRight + 26, y + 4, groups[g], "start");
  }
  return s;
}

std::size_t group_index(const std::vector<std::string>& groups, const std::string& g) {
  return static_cast<std::size_t>(std::lower_bound(groups.begin(), groups.end(), g) - groups.begin());
}

}  // namespace

std::string complexity_svg(const std::vector<SurveyRecord>& records) {
  const std::vector<std::string> groups = survey_groups(records);
  double lo = 1, hi = 10, top = 1;  // decades of hexes, and the largest ||M||_F
  bool any = false;
  for (const SurveyRecord& r : records) {
    if (!r.complexity_all || !r.hexes || *r.hexes <= 0) continue;
    const double d = std::log10(static_cast<double>(*r.hexes));
    lo = any ? std::min(lo, std::floor(d)) : std::floor(d);
    hi = any ? std::max(hi, std::ceil(d)) : std::max(std::ceil(d), std::floor(d) + 1);
    top = std::max(top, *r.complexity_all);
    any = true;
  }
  if (hi <= lo) hi = lo + 1;
  const double ymax = std::ceil(top / 10) * 10;
  std::string s = header("complexity ||M||_F of all sheets against hexes");
  for (int d = static_cast<int>(lo); d <= static_cast<int>(hi); ++d) {
    const double x = kLeft + (d - lo) / (hi - lo) * kPlotW;
    s += text_at(x, kTop + kPlotH + 16, "1e" + std::to_string(d), "middle");
  }
  for (int k = 0; k <= 5; ++k) {
    const double y = kTop + kPlotH - kPlotH * k / 5.0;
    s += text_at(kLeft - 6, y + 4, num(ymax * k / 5.0), "end");
  }
  s += text_at(kLeft + kPlotW / 2, kHeight - 18, "hexes (log scale)", "middle");
  s += text_at(18, kTop + kPlotH / 2, "||M||_F", "middle",
               (" transform=\"rotate(-90 18 " + num(kTop + kPlotH / 2) + ")\"").c_str());
  for (const SurveyRecord& r : records) {
    if (!r.complexity_all || !r.hexes || *r.hexes <= 0) continue;
    const double x = kLeft + (std::log10(static_cast<double>(*r.hexes)) - lo) / (hi - lo) * kPlotW;
    const double y = kTop + kPlotH - *r.complexity_all / ymax * kPlotH;
    s += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"4\" fill=\"" + colour(group_index(groups, r.group)) +
         "\" fill-opacity=\"0.8\"><title>" + xml_escape(r.file) + "</title></circle>\n";
  }
  return s + legend(groups) + "</svg>\n";
}

std::string effectiveness_svg(const std::vector<SurveyRecord>& records) {
  const std::vector<std::string> groups = survey_groups(records);
  std::string s = header("effectiveness of the main sheets per group");
  for (int k = 0; k <= 4; ++k) {
    const double y = kTop + kPlotH - kPlotH * k / 4.0;
    s += text_at(kLeft - 6, y + 4, std::to_string(25 * k) + "%", "end");
  }
  const double column = kPlotW / static_cast<double>(std::max<std::size_t>(1, groups.size()));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double cx = kLeft + column * (static_cast<double>(g) + 0.5);
    double sum = 0;
    std::size_t n = 0;
    for (const SurveyRecord& r : records) {
      if (r.group != groups[g] || !r.effectiveness) continue;
      // Spread the dots over the column in a fixed pattern, so that equal values stay visible.
      const double dx = (static_cast<double>(n % 7) - 3) * column / 24;
      const double y = kTop + kPlotH - *r.effectiveness * kPlotH;
      s += "<circle cx=\"" + num(cx + dx) + "\" cy=\"" + num(y) + "\" r=\"4\" fill=\"" + colour(g) +
           "\" fill-opacity=\"0.8\"><title>" + xml_escape(r.file) + "</title></circle>\n";
      sum += *r.effectiveness;
      ++n;
    }
    if (n > 0) {
      const double y = kTop + kPlotH - sum / static_cast<double>(n) * kPlotH;
      s += "<line x1=\"" + num(cx - column / 4) + "\" x2=\"" + num(cx + column / 4) + "\" y1=\"" + num(y) + "\" y2=\"" +
           num(y) + "\" stroke=\"#222\" stroke-width=\"2\"/>\n";
    }
    s += text_at(cx, kTop + kPlotH + 16, std::to_string(n) + " meshes", "middle");
  }
  s += text_at(kLeft + kPlotW / 2, kHeight - 18, "group (bar: mean)", "middle");
  return s + legend(groups) + "</svg>\n";
}

}  // namespace hexproof::cli
