// Writing a JSON document to a file or to standard output ("-").
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace hexproof::cli {

// Writes `doc` (indented, newline-terminated) to `target`; "-" means stdout. Throws
// std::runtime_error naming the file when it cannot be written.
void write_json(const nlohmann::json& doc, const std::string& target);

}  // namespace hexproof::cli
