// The survey's pictures as SVG (deterministic text: same records, same bytes):
//   survey_complexity.svg     ||M||_F of all sheets against the hex count (log scale), one
//                             colour per group;
//   survey_effectiveness.svg  the effectiveness of every analysed mesh, one column per group,
//                             with the group's mean.
#pragma once

#include <string>
#include <vector>

#include "cli/survey_record.h"

namespace hexproof::cli {

inline constexpr const char* kComplexitySvg = "survey_complexity.svg";
inline constexpr const char* kEffectivenessSvg = "survey_effectiveness.svg";

std::string complexity_svg(const std::vector<SurveyRecord>& records);
std::string effectiveness_svg(const std::vector<SurveyRecord>& records);

}  // namespace hexproof::cli
