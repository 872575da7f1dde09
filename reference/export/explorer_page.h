// The explorer page: the bundled page template (embedded in the hexproof binary) with the data
// blob of explorer_data.h put in its one placeholder.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "reference/export/explorer_data.h"

namespace hexproof {

// The placeholder the template holds once, inside <script type="application/octet-stream">.
inline constexpr std::string_view kExplorerDataPlaceholder = "__HEXPROOF_EXPLORER_DATA__";

// The page text: the template with `payload` (explorer_payload) in place of the placeholder.
// Throws std::invalid_argument when the template lacks the placeholder.
std::string explorer_page(std::string_view page_template, std::string_view payload);

// Writes the page to `path` (creating its folder). Throws std::runtime_error when it cannot.
void write_explorer_page(std::string_view page_template, const ExplorerData& data, const std::filesystem::path& path);

}  // namespace hexproof
