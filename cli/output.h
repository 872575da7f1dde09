// Writing a JSON document to a file or to standard output ("-").
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reference/report/json_stream.h"

namespace hexproof::cli {

// Documents whose compact form is at least this long are written compact.
inline constexpr std::size_t kIndentLimit = std::size_t{4} << 20;

// Writes `doc` (indented below kIndentLimit, newline-terminated) to `target`; "-" means
// stdout. Placeholders in `doc` are written by their `deferred` writers (write_json_stream).
// Throws std::runtime_error naming the file when it cannot be written.
void write_json(const nlohmann::json& doc, const std::string& target, const DeferredJson& deferred = {});

}  // namespace hexproof::cli
