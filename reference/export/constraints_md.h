// The "Constraints ([SJ08])" section of report.md: boundary constraints per surface, curve and
// vertex, the sheet quality table (worst sheets first) and the doublets.
#pragma once

#include <string>

#include "reference/constraints/constraints.h"

namespace hexproof {

// Markdown text starting with a "## Constraints ([SJ08])" heading and ending with a blank line.
// Tables are cut to `max_rows` rows (the counts above them are complete).
std::string constraints_markdown(const ConstraintReport& report, std::size_t max_rows = 20);

}  // namespace hexproof
