// The explorer page: the bundled page template (embedded in the hexproof binary) with the data
// blob of explorer_data.h put in its one placeholder.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace hexproof {

// The placeholder the template holds once, inside <script type="application/json">.
inline constexpr std::string_view kExplorerDataPlaceholder = "__HEXPROOF_EXPLORER_DATA__";

// The page text. Throws std::invalid_argument when the template lacks the placeholder. "</" in
// the data is written "<\/" so that no string can close the script element.
std::string explorer_page(std::string_view page_template, const nlohmann::json& data);

// Writes the page to `path` (creating its folder). Throws std::runtime_error when it cannot.
void write_explorer_page(std::string_view page_template, const nlohmann::json& data,
                         const std::filesystem::path& path);

}  // namespace hexproof
