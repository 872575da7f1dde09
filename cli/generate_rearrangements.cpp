// generate relabel, perturb and mirror: the same mesh renumbered, jittered or reflected.
#include <memory>
#include <string>

#include "cli/generate_kinds.h"
#include "generators/perturb.h"
#include "generators/relabel.h"
#include "reference/io/mesh_io.h"

using namespace hexproof::generators;

namespace hexproof::cli::generate {

Command add_relabel(CLI::App& generate) {
  struct Args {
    std::string input, out;
    std::uint64_t seed = 1;
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("relabel", "Random renumbering of vertices, hexes and each hex's corners");
  add_input(kind, a->input);
  kind->add_option("--seed", a->seed, "Seed (same seed, same bytes)")->capture_default_str();
  add_output(kind, a->out);
  return {kind, [a] {
            return write_generated(a->out, {a->input}, a->input,
                                   [&] { return relabel(read_mesh(a->input).mesh, a->seed); });
          }};
}

Command add_perturb(CLI::App& generate) {
  struct Args {
    std::string input, out;
    double amplitude = 0.2;
    std::uint64_t seed = 1;
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("perturb", "Random vertex jitter that keeps every hex untangled");
  add_input(kind, a->input);
  kind->add_option("--amplitude", a->amplitude, "Largest move, as a fraction of the shortest edge at the vertex")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  kind->add_option("--seed", a->seed, "Seed (same seed, same bytes)")->capture_default_str();
  add_output(kind, a->out);
  return {kind, [a] {
            return write_generated(a->out, {a->input}, a->input,
                                   [&] { return perturb(read_mesh(a->input).mesh, a->amplitude, a->seed); });
          }};
}

Command add_mirror(CLI::App& generate) {
  struct Args {
    std::string input, out, axis = "x";
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("mirror", "Reflect in a coordinate plane (hexes renumbered to stay positive)");
  add_input(kind, a->input);
  kind->add_option("--axis", a->axis, "Normal of the mirror plane")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] {
            const int axis = a->axis == "x" ? 0 : a->axis == "y" ? 1 : 2;
            return write_generated(a->out, {a->input}, a->input,
                                   [&] { return mirror(read_mesh(a->input).mesh, axis); });
          }};
}

}  // namespace hexproof::cli::generate
