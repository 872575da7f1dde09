#include "reference/export/matrix_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "reference/io/atomic_file.h"
#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// Base hues of the three relations; saturation goes from 35% to 100% with the value.
std::string colour(RelationKind k, double strength) {
  const int hue = k == RelationKind::kAdjacent ? 215 : k == RelationKind::kIntersecting ? 125 : 0;
  const double saturation = 35 + 65 * strength;
  return "hsl(" + std::to_string(hue) + "," + fmt("%.0f", saturation) + "%,45%)";
}

// The members index the matrix's rows: each must be a class of it, and none twice.
template <class Ids>
void check_members(const ComplexityMatrix<Ids>& matrix, std::span<const typename Ids::ClassId> members) {
  std::vector<std::uint32_t> sorted = raw_ids(members);
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty() && sorted.back() >= matrix.size()) {
    throw UsageError("matrix view: class " + std::to_string(sorted.back()) + " but the matrix has " +
                     std::to_string(matrix.size()) + " classes");
  }
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw UsageError("matrix view: a class is listed twice");
}

// The legend right of the matrix, its left edge at lx: the three relation colours, the
// diagonal's square and ||M||_F.
void append_legend(std::string& out, double lx, double margin, double frobenius) {
  const char* names[3] = {"adjacent", "intersecting", "hybrid"};
  const RelationKind kinds[3] = {RelationKind::kAdjacent, RelationKind::kIntersecting, RelationKind::kHybrid};
  for (int k = 0; k < 3; ++k) {
    const double ly = margin + 20.0 * k;
    out += fmt("<circle cx=\"%.0f\" cy=\"%.0f\" r=\"6\" ", lx, ly) + "fill=\"" + colour(kinds[k], 1.0) + "\"/>\n";
    out += fmt("<text x=\"%.0f\" y=\"%.0f\" font-family=\"sans-serif\" font-size=\"12\" dominant-baseline=\"middle\">",
               lx + 12, ly) +
           names[k] + "</text>\n";
  }
  out += fmt("<rect x=\"%.0f\" y=\"%.0f\" width=\"12\" height=\"12\" fill=\"rgb(60,60,60)\"/>\n", lx - 6, margin + 54);
  out +=
      fmt("<text x=\"%.0f\" y=\"%.0f\" font-family=\"sans-serif\" font-size=\"12\" dominant-baseline=\"middle\">c_i "
          "(diagonal)</text>\n",
          lx + 12, margin + 60);
  out += fmt("<text x=\"%.0f\" y=\"%.0f\" font-family=\"sans-serif\" font-size=\"11\">||M||_F = %.4f</text>\n", lx - 6,
             margin + 90, frobenius);
}

// A row's label left of the matrix and the same label, turned, above its column.
void append_labels(std::string& out, const std::string& label, double margin, double y, double cell) {
  out += fmt("<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"%.0f\" text-anchor=\"end\" "
             "dominant-baseline=\"middle\">",
             margin - 4, y, std::min(cell * 0.6, 11.0)) +
         label + "</text>\n";
  out += fmt("<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"%.0f\" text-anchor=\"start\" ", y,
             margin - 4, std::min(cell * 0.6, 11.0)) +
         fmt("transform=\"rotate(-90 %.1f %.1f)\">", y, margin - 4) + label + "</text>\n";
}

}  // namespace

template <class Ids>
std::string matrix_svg(const ComplexityMatrix<Ids>& matrix, std::span<const typename Ids::ClassId> members_in,
                       const std::string& title, const std::string& label_prefix) {
  check_members(matrix, members_in);
  const SubsetMetrics<Ids> metrics = matrix.evaluate(members_in);
  const auto& members = metrics.members;  // increasing ids
  const std::size_t n = members.size();
  const ClassRelations<Ids>& rel = matrix.relations();
  // Importance order: row sum of off-diagonal entries within the set, highest first.
  std::vector<double> row_sum(n, 0);
  std::vector<std::size_t> order(n);
  double max_entry = 0, max_diag = 0;
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = i;
    for (std::size_t j = 0; j < n; ++j) {
      if (i != j) row_sum[i] += matrix.entry(members[i], members[j]);
    }
    max_diag = std::max(max_diag, metrics.diagonal[i]);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) max_entry = std::max(max_entry, matrix.entry(members[i], members[j]));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return row_sum[a] > row_sum[b]; });

  const double cell = n <= 40 ? 24 : n <= 150 ? 10 : 4, margin = 60, legend = 150;
  const double size = margin + cell * static_cast<double>(n);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n",
             size + legend, size + 30, size + legend, size + 30);
  out += "<title>" + title + "</title>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out += fmt("<text x=\"%.0f\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">", margin) + title + "</text>\n";
  out += fmt("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#bbb\"/>\n", margin,
             margin, cell * static_cast<double>(n), cell * static_cast<double>(n));
  const bool labels = cell >= 10;
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = order[r];
    const double y = margin + cell * (static_cast<double>(r) + 0.5);
    if (labels) append_labels(out, label_prefix + std::to_string(members[i].value), margin, y, cell);
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t j = order[c];
      const double x = margin + cell * (static_cast<double>(c) + 0.5);
      if (i == j) {
        const double t = max_diag > 0 ? metrics.diagonal[i] / max_diag : 0;
        const double side = cell * (0.3 + 0.6 * t);
        const int grey = static_cast<int>(150 - 110 * t);
        out += fmt("<rect class=\"diagonal\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" ", x - side / 2,
                   y - side / 2, side, side) +
               "fill=\"rgb(" + std::to_string(grey) + "," + std::to_string(grey) + "," + std::to_string(grey) + ")\">" +
               fmt("<title>c = %.4g</title></rect>\n", metrics.diagonal[i]);
        continue;
      }
      const std::uint32_t idx = rel.find(members[i], members[j]);
      if (idx == kNone) continue;
      const double v = matrix.value(idx);
      const double t = max_entry > 0 ? v / max_entry : 0;
      const RelationKind kind = rel.list()[idx].kind;
      out += std::string("<circle class=\"") + relation_kind_name(kind) + "\" " +
             fmt("cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" ", x, y, cell * (0.15 + 0.3 * t));
      out += "fill=\"" + colour(kind, t) + "\">" + fmt("<title>m = %.4g</title></circle>\n", v);
    }
  }
  append_legend(out, size + 15, margin, metrics.frobenius);
  out += "</svg>\n";
  return out;
}

template <class Ids>
void write_matrix_svg(const ComplexityMatrix<Ids>& matrix, std::span<const typename Ids::ClassId> members,
                      const std::string& title, const std::filesystem::path& path, const std::string& label_prefix) {
  const std::string text = matrix_svg(matrix, members, title, label_prefix);
  io::write_file_atomically(path, text);
}

template std::string matrix_svg(const SheetMatrix&, std::span<const SheetId>, const std::string&, const std::string&);
template std::string matrix_svg(const ChordMatrix&, std::span<const ChordId>, const std::string&, const std::string&);
template void write_matrix_svg(const SheetMatrix&, std::span<const SheetId>, const std::string&,
                               const std::filesystem::path&, const std::string&);
template void write_matrix_svg(const ChordMatrix&, std::span<const ChordId>, const std::string&,
                               const std::filesystem::path&, const std::string&);

}  // namespace hexproof
