#include "reference/main_sheets/main_selection.h"

#include <algorithm>

namespace hexproof {

template <class Ids>
MainSelection<Ids> select_main(const ComplexityMatrix<Ids>& matrix, const CoverSearchInput<Ids>& search,
                               bool include_all_set) {
  using ClassId = typename Ids::ClassId;
  using Ranked = RankedCandidate<Ids>;
  MainSelection<Ids> out;
  const auto classes = matrix.classes();
  const std::vector<ClassId> all(classes.begin(), classes.end());
  out.all_metrics = matrix.evaluate(all);
  std::vector<std::vector<ClassId>> candidates = candidate_covers(search);
  if (include_all_set && std::find(candidates.begin(), candidates.end(), all) == candidates.end()) {
    candidates.push_back(all);
  }
  out.candidate_count = candidates.size();
  std::vector<Ranked> ranked;
  ranked.reserve(candidates.size());
  for (auto& c : candidates) {
    const double s = matrix.score(c);
    ranked.push_back({std::move(c), s});
  }
  std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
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

template MainSelection<SheetIds> select_main(const ComplexityMatrix<SheetIds>&, const CoverSearchInput<SheetIds>&,
                                             bool);
template MainSelection<ChordIds> select_main(const ComplexityMatrix<ChordIds>&, const CoverSearchInput<ChordIds>&,
                                             bool);

}  // namespace hexproof
