#include "properties/metric_properties.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hexproof::properties {
namespace {

std::string str(std::size_t x) { return std::to_string(x); }
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}
bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// The off-diagonal entries of row `a` restricted to `members` (sorted).
std::vector<double> row(const SheetDecomposition& d, SheetId a, const std::vector<SheetId>& members) {
  std::vector<double> out;
  for (SheetId b : members) {
    if (b != a) out.push_back(d.matrix().entry(a, b));
  }
  return out;
}

std::vector<SheetId> all_sheets(const SheetDecomposition& d) {
  const auto ids = d.sheets().sheet_ids();
  return {ids.begin(), ids.end()};
}

std::string check_subset(const SheetDecomposition& d, const SheetDecomposition::Metrics& m, const char* which,
                         bool diagonal) {
  double off = 0, diag = 0;
  for (std::size_t i = 0; i < m.members.size(); ++i) {
    const SheetId a = m.members[i];
    double sum = 0;
    std::size_t nonzero = 0;
    for (double v : row(d, a, m.members)) {
      off += v * v;
      sum += std::abs(v);
      nonzero += v != 0;
    }
    double c = sum;
    if (d.profile() == MetricProfile::kPaper) {
      const double i3 = d.sheets().i3(a);
      c = (nonzero ? sum / static_cast<double>(nonzero) : 0.0) + d.sheets().i2(a) + (i3 + 1) * (i3 + 1);
    }
    if (diagonal && !close(c, m.diagonal[i]))
      return std::string(which) + " matrix: c_" + str(a.value) + " = " + num(m.diagonal[i]) + ", the profile gives " + num(c);
    diag += m.diagonal[i] * m.diagonal[i];
  }
  if (!diagonal) {
    if (!close(std::sqrt(off), m.off_diagonal_frobenius))
      return std::string(which) + " matrix: ||M - diag||_F = " + num(m.off_diagonal_frobenius) + ", entries give " +
             num(std::sqrt(off));
    if (!close(std::sqrt(off + diag), m.frobenius))
      return std::string(which) + " matrix: ||M||_F = " + num(m.frobenius) + ", entries give " +
             num(std::sqrt(off + diag));
    const double score = m.members.empty() ? 0.0 : m.off_diagonal_frobenius / static_cast<double>(m.members.size());
    if (!close(score, m.score))
      return std::string(which) + " matrix: score " + num(m.score) + ", expected " + num(score);
  }
  return {};
}

}  // namespace

std::string matrix_entries_follow_the_formula(const SheetDecomposition& d) {
  const SheetDecomposition::Matrix& m = d.matrix();
  for (std::uint32_t r = 0; r < d.relations().list().size(); ++r) {
    const SheetDecomposition::Relation& x = d.relations().list()[r];
    const double p = m.p(r), I = x.groups;
    const std::string at = "(" + str(x.a.value) + ", " + str(x.b.value) + ")";
    if (!(x.a < x.b)) return "relation " + at + " is not ordered";
    if (p < 0 || (d.profile() == MetricProfile::kPaper && p > 0.5 + 1e-12)) return "p = " + num(p) + " at " + at;
    if (x.groups > x.shared_cells) return "I exceeds the shared cells at " + at;
    if ((x.groups > 0) != (x.shared_cells > 0)) return "I and shared cells disagree at " + at;
    if ((x.kind == RelationKind::kAdjacent) != (x.shared_cells == 0)) return "kind and shared cells disagree at " + at;
    // The paper's reading: p > 0 exactly for hybrid pairs among intersecting ones. The released
    // code's keeps p > 0 on intersecting pairs that share only boundary side patches.
    if (d.profile() == MetricProfile::kPaper && x.shared_cells > 0 && (x.kind == RelationKind::kHybrid) != (p > 0))
      return "kind and p disagree at " + at;
    const double expected = x.kind == RelationKind::kAdjacent       ? p
                            : x.kind == RelationKind::kIntersecting ? I
                                                                    : (p + 1) * I;
    if (!close(expected, m.value(r)) || !close(expected, m.entry(x.a, x.b)))
      return "m" + at + " = " + num(m.value(r)) + ", the formula gives " + num(expected);
  }
  return {};
}

std::string diagonal_entries_follow_the_profile(const SheetDecomposition& d) {
  if (auto v = check_subset(d, d.main().all_metrics, "full", true); !v.empty()) return v;
  return check_subset(d, d.main().main_metrics, "main", true);
}

std::string frobenius_norms_add_up(const SheetDecomposition& d) {
  if (auto v = check_subset(d, d.main().all_metrics, "full", false); !v.empty()) return v;
  return check_subset(d, d.main().main_metrics, "main", false);
}

std::string norms_ordered(const SheetDecomposition& d) {
  for (const SheetDecomposition::Metrics* m : {&d.main().all_metrics, &d.main().main_metrics}) {
    if (m->off_diagonal_frobenius > m->frobenius + 1e-12) return "||M - diag||_F exceeds ||M||_F";
  }
  const double k = static_cast<double>(d.main().main.size());
  if (d.profile() == MetricProfile::kPaper && d.main().main_metrics.frobenius + 1e-12 < std::sqrt(k))
    return "||M_main||_F = " + num(d.main().main_metrics.frobenius) + " < sqrt(|main|)";
  return {};
}

std::string main_selection_well_formed(const SheetDecomposition& d) {
  const auto& main = d.main().main;
  for (std::size_t i = 0; i < main.size(); ++i) {
    if (main[i].value >= d.sheets().sheet_count()) return "main sheet " + str(main[i].value) + " out of range";
    if (i > 0 && main[i] <= main[i - 1]) return "main sheets not increasing and distinct";
  }
  bool any = false;
  for (SheetId s : d.sheets().sheet_ids()) any |= !d.sheets().components(s).empty();
  if (any == main.empty()) return any ? "no main sheet although sheets exist" : "main sheets without any sheet";
  if (d.main().main_metrics.members != main) return "main metrics are not those of the main set";
  if (d.main().all_metrics.members != all_sheets(d)) return "full metrics are not those of every sheet";
  const double all = d.main().all_metrics.frobenius;
  const double expected = all > 0 ? d.main().main_metrics.frobenius / all : 0.0;
  if (!close(expected, d.main().effectiveness))
    return "effectiveness " + num(d.main().effectiveness) + ", norms give " + num(expected);
  return {};
}

std::string effectiveness_bounded(const SheetDecomposition& d) {
  const SheetDecomposition::Main& s = d.main();
  if (s.all_metrics.members.empty()) return s.effectiveness == 0 ? std::string() : "effectiveness without sheets";
  if (d.profile() == MetricProfile::kXu2018Code) {
    // Every entry, diagonal included, comes from relations: with none among the main sheets
    // ||M_main||_F is 0 (and so is effectiveness, also when ||M_all||_F is 0 by convention).
    if (s.effectiveness < 0 || s.effectiveness > 1 + 1e-12)
      return "effectiveness " + num(s.effectiveness) + " outside [0, 1] (xu2018-code)";
    if ((s.effectiveness == 0) != (s.main_metrics.off_diagonal_frobenius == 0))
      return "effectiveness " + num(s.effectiveness) +
             " but ||M_main - diag||_F = " + num(s.main_metrics.off_diagonal_frobenius);
    return {};
  }
  if (!(s.effectiveness > 0)) return "effectiveness " + num(s.effectiveness) + " is not positive";
  double D2 = 0;
  for (double c : s.all_metrics.diagonal) D2 += c * c;
  const double D = std::sqrt(D2), O = s.all_metrics.off_diagonal_frobenius, Om = s.main_metrics.off_diagonal_frobenius;
  const double bound = std::sqrt((D + O) * (D + O) + Om * Om) / s.all_metrics.frobenius;
  if (s.effectiveness > bound * (1 + 1e-12))
    return "effectiveness " + num(s.effectiveness) + " exceeds sqrt((D + O)^2 + O_main^2) / ||M|| = " + num(bound);
  if (s.effectiveness > kPaperEffectivenessBound)
    return "effectiveness " + num(s.effectiveness) + " exceeds the golden ratio";
  return {};
}

}  // namespace hexproof::properties
