#include "reference/main_sheets/main_selection.h"

#include <algorithm>
#include <numeric>

namespace hexproof {

MainSelection select_main(const ComplexityMatrix& matrix, const CoverSearchInput& search, bool include_all_set) {
  MainSelection out;
  std::vector<std::uint32_t> all(matrix.size());
  std::iota(all.begin(), all.end(), 0u);
  out.all_metrics = matrix.evaluate(all);
  std::vector<std::vector<std::uint32_t>> candidates = candidate_covers(search);
  if (include_all_set && std::find(candidates.begin(), candidates.end(), all) == candidates.end()) {
    candidates.push_back(all);
  }
  out.candidate_count = candidates.size();
  std::vector<RankedCandidate> ranked;
  ranked.reserve(candidates.size());
  for (auto& c : candidates) {
    const double s = matrix.score(c);
    ranked.push_back({std::move(c), s});
  }
  std::sort(ranked.begin(), ranked.end(), [](const RankedCandidate& a, const RankedCandidate& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.members.size() != b.members.size()) return a.members.size() < b.members.size();
    return a.members < b.members;
  });
  if (!ranked.empty()) out.main = ranked.front().members;
  out.main_metrics = matrix.evaluate(out.main);
  out.effectiveness = out.all_metrics.frobenius > 0 ? out.main_metrics.frobenius / out.all_metrics.frobenius : 0.0;
  ranked.resize(std::min<std::size_t>(ranked.size(), 5));
  out.top = std::move(ranked);
  return out;
}

}  // namespace hexproof
