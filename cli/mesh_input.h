// How the mesh-reading commands (analyze, validate, constraints, convert, explore) read their
// input: the reader's repair options and the warnings they print when a repair was applied.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "reference/io/mesh_io.h"

namespace hexproof::cli {

struct MeshInput {
  bool retype_hex = false;  // --retype-hex
};

// Registers --retype-hex on `cmd`.
void add_mesh_input_options(CLI::App* cmd, MeshInput& input);

// Reads `path` with those options, printing a warning to stderr for each repair made.
ReadResult read_input(const std::string& path, const MeshInput& input);

}  // namespace hexproof::cli
