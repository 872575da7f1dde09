// Writing a JSON document to a file or to standard output ("-"), and refusing outputs that
// would replace an input.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/report/json_stream.h"

namespace hexproof::cli {

// Documents whose compact form is at least this long are written compact.
inline constexpr std::size_t kIndentLimit = std::size_t{4} << 20;

// Writes `doc` (indented below kIndentLimit, newline-terminated) to `target`; "-" means
// stdout. Placeholders in `doc` are written by their `deferred` writers (write_json_stream).
// The file is replaced atomically (io::AtomicFile): an interrupted write leaves the old file.
// Throws std::runtime_error naming the file and the reason when it cannot be written.
void write_json(const nlohmann::json& doc, const std::string& target, const DeferredJson& deferred = {});

// Called by every command before it reads anything. Registers the `inputs` as protected
// (io::protect_input) and throws io::SameFileError (exit 2), naming both paths, when one of
// the `outputs` (empty and "-" skipped) is the same file as an input, or when a file of
// `out_dir` that --out would replace (report.md, base_complex.vtu, matrix.svg, ...) is one.
// The inputs given to refuse_outputs_over_inputs, joined by ", ", so that an error without a
// file of its own (out of memory) can still name what it concerns; empty before the call.
std::string command_inputs();

void refuse_outputs_over_inputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                                const std::string& out_dir = "");

}  // namespace hexproof::cli
