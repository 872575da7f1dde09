// The kinds of `hexproof generate`: each registers its own subcommand, options and run function
// (generate_command.cpp lists them), and shares only the helpers below.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::cli::generate {

// New meshes: generate_new_meshes.cpp.
Command add_grid(CLI::App& generate);
Command add_polycube(CLI::App& generate);
Command add_tetsplit(CLI::App& generate);
Command add_octree(CLI::App& generate);
Command add_sweep(CLI::App& generate);
// Sheet operations on a mesh: generate_sheet_operations.cpp.
Command add_pillow(CLI::App& generate);
Command add_graft(CLI::App& generate);
Command add_cut(CLI::App& generate);
Command add_dice(CLI::App& generate);
Command add_extract(CLI::App& generate);
// The same mesh renumbered or moved: generate_rearrangements.cpp.
Command add_relabel(CLI::App& generate);
Command add_perturb(CLI::App& generate);
Command add_mirror(CLI::App& generate);

// -o,--output (required) and the input mesh (a required positional).
void add_output(CLI::App* kind, std::string& path);
void add_input(CLI::App* kind, std::string& path);
// "--NAME a,b,c": exactly `n` finite numbers, comma-separated.
CLI::Option* add_numbers(CLI::App* kind, const std::string& name, std::vector<double>& values, int n,
                         const std::string& description);
// "--NAME a,b,...": vertex or hex ids, comma-separated; `n` of them, or any number when n is 0.
CLI::Option* add_ids(CLI::App* kind, const std::string& name, std::vector<std::uint32_t>& ids, int n,
                     const std::string& description);
// --seed for a kind without randomness, added last: scripts may pass one to every kind, and
// this one says so on stderr rather than ignoring it silently.
void add_unused_seed(CLI::App* kind);

// What every kind ends with: the output's format checked and kept off every input before
// anything is read, `make` run, its mesh written. Errors that concern `input` (when not empty)
// are prefixed with its name, as ParseError already is.
int write_generated(const std::string& output, const std::vector<std::string>& inputs, const std::string& input,
                    const std::function<HexMesh()>& make);

// Throws InvalidMeshError naming the failed checks when `m` is not valid; when `input` is given
// and also invalid, the error says that the input was already invalid.
void require_valid(const HexMesh& m, const char* what, const HexMesh* input = nullptr);

}  // namespace hexproof::cli::generate
