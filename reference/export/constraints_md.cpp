#include "reference/export/constraints_md.h"

#include <algorithm>
#include <cstdio>

namespace hexproof {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
std::string stats(const Stats& s) {
  if (s.count == 0) return "-";
  std::string out = num(s.min);
  out += " / ";
  out += num(s.mean);
  out += " / ";
  out += num(s.max);
  return out;
}
std::string ids(const std::vector<std::uint32_t>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    out += std::to_string(v[i]);
  }
  return out.empty() ? std::string("-") : out;
}
const char* yes(bool b) { return b ? "yes" : "**no**"; }

// The sentence that says how the features were found and how many there are.
void append_features(const BoundaryFeatures& ft, std::string& md) {
  md += "Boundary features ";
  if (ft.from_tags) {
    md += "from the file's tags";
  } else {
    md += "where neighbouring boundary quads turn by more than ";
    md += num(ft.angle_deg);
    md += " degrees";
  }
  md += ": **";
  md += std::to_string(ft.surface_count);
  md += "** surfaces, **";
  md += std::to_string(ft.curves.chains.size());
  md += "** curves, **";
  md += std::to_string(ft.vertices.size());
  md += "** vertices (`features.vtu`). Definitions: docs/constraints.md.\n\n";
}

// The three boundary constraints, satisfied / total.
void append_constraint_summary(const ConstraintReport& r, std::string& md) {
  md += "| boundary constraint | satisfied |\n|---|---|\n";
  md += "| 1. each surface captured by one sheet | ";
  md += std::to_string(r.surfaces_satisfied());
  md += " / ";
  md += std::to_string(r.surfaces.size());
  md += " |\n| 2. each curve followed by consecutive chords | ";
  md += std::to_string(r.curves_satisfied());
  md += " / ";
  md += std::to_string(r.curves.size());
  md += " |\n| 3. each vertex with enough centroids | ";
  md += std::to_string(r.vertices_satisfied());
  md += " / ";
  md += std::to_string(r.vertices.size());
  md += " |\n\n";
}

// One row per feature surface (at most max_rows).
void append_surface_table(const ConstraintReport& r, std::size_t max_rows, std::string& md) {
  md += "| surface | quads | sheets | patches | transition hexes | one sheet |\n|---|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < r.surfaces.size() && s < max_rows; ++s) {
    const SurfaceCapture& c = r.surfaces[s];
    md += "| ";
    md += std::to_string(s);
    md += " | ";
    md += std::to_string(c.faces);
    md += " | ";
    md += ids(c.sheets);
    md += " | ";
    md += std::to_string(c.patches);
    md += " | ";
    md += std::to_string(c.transition_hexes.size());
    md += " | ";
    md += yes(c.satisfied());
    md += " |\n";
  }
  if (r.surfaces.size() > max_rows) {
    md += "\n(";
    md += std::to_string(r.surfaces.size() - max_rows);
    md += " more surfaces)\n";
  }
  md += "\n";
}

// One row per sheet, worst minimum orthogonality first (at most max_rows).
void append_sheet_quality(const ConstraintReport& r, std::size_t max_rows, std::string& md) {
  std::vector<std::uint32_t> order = worst_sheets(r, SheetMeasure::kOrthogonality, r.sheets.size());
  std::vector<std::uint8_t> listed(r.sheets.size(), 0);
  for (std::uint32_t s : order) listed[s] = 1;
  for (std::uint32_t s = 0; s < r.sheets.size(); ++s) {
    if (!listed[s]) order.push_back(s);
  }
  md += "Sheet quality, min / mean / max (worst orthogonality first):\n\n";
  md += "| sheet | hexes | orthogonality (deg) | curvature (deg) | keystone | density | regular edges |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < order.size() && i < max_rows; ++i) {
    const SheetQuality& q = r.sheets[order[i]];
    md += "| ";
    md += std::to_string(order[i]);
    md += " | ";
    md += std::to_string(q.hexes);
    md += " | ";
    md += stats(q.orthogonality);
    md += " | ";
    md += stats(q.curvature);
    md += " | ";
    md += stats(q.keystone);
    md += " | ";
    md += stats(q.density);
    md += " | ";
    md += num(100.0 * q.regularity());
    md += "% |\n";
  }
  if (r.sheets.size() > max_rows) {
    md += "\n(";
    md += std::to_string(r.sheets.size() - max_rows);
    md += " more sheets)\n";
  }
}

void append_doublets(const ConstraintReport& r, std::string& md) {
  md += "\nDoublets: ";
  md += std::to_string(r.hex_doublets.size());
  md += " hex pairs sharing two or more faces, ";
  md += std::to_string(r.face_doublets.size());
  md +=
      " boundary quad pairs sharing two edges; near-doublets (a hex folded over a boundary edge of interior angle "
      "at least ";
  md += num(180.0 - r.near_doublet_deg);
  md += " degrees): ";
  md += std::to_string(r.near_doublets.size());
  md += ".\n\n";
}

}  // namespace

std::string constraints_markdown(const ConstraintReport& r, std::size_t max_rows) {
  std::string md = "## Constraints ([SJ08])\n\n";
  append_features(r.features, md);
  append_constraint_summary(r, md);
  append_surface_table(r, max_rows, md);
  append_sheet_quality(r, max_rows, md);
  append_doublets(r, md);
  return md;
}

}  // namespace hexproof
