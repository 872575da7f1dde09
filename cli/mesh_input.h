// How the mesh-reading commands (analyze, validate, constraints, convert, explore) read their
// input: the reader's repair options and the warnings they print when a repair was applied.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "reference/io/mesh_io.h"
#include "reference/mesh/unglue.h"

namespace hexproof::cli {

struct MeshInput {
  bool retype_hex = false;  // --retype-hex
  bool unglue = false;      // --unglue
};

// Registers --retype-hex and --unglue on `cmd`.
void add_mesh_input_options(CLI::App* cmd, MeshInput& input);

// Reads `path` with those options, printing a note to stderr for each repair made. With
// --unglue the seams are split (unglue.h) and, when `unglued` is given, what was split is
// stored there.
ReadResult read_input(const std::string& path, const MeshInput& input, UnglueReport* unglued = nullptr);

// The `unglued` key of the JSON reports: how many vertices were split, into how many new ones,
// and which (each original id with its new copies).
nlohmann::json unglue_json(const UnglueReport& r);

}  // namespace hexproof::cli
