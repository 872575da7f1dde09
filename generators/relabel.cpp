#include "generators/relabel.h"

#include <algorithm>
#include <numeric>

#include "generators/random.h"

namespace hexproof::generators {

const std::array<std::array<std::uint8_t, 8>, 24>& cube_rotations() {
  // Closure of two quarter turns (about z and about x) under composition.
  static const auto table = [] {
    using Perm = std::array<std::uint8_t, 8>;
    const Perm rz = {3, 0, 1, 2, 7, 4, 5, 6};
    const Perm rx = {3, 2, 6, 7, 0, 1, 5, 4};
    std::vector<Perm> found = {{0, 1, 2, 3, 4, 5, 6, 7}};
    for (std::size_t i = 0; i < found.size(); ++i) {
      for (const Perm& g : {rz, rx}) {
        Perm next{};
        for (int k = 0; k < 8; ++k) next[k] = found[i][g[k]];
        if (std::find(found.begin(), found.end(), next) == found.end()) found.push_back(next);
      }
    }
    std::array<Perm, 24> out{};
    std::copy_n(found.begin(), 24, out.begin());
    return out;
  }();
  return table;
}

HexMesh relabel(const HexMesh& mesh, std::uint64_t seed, Relabelling* used) {
  SplitMix64 rng(seed);
  Relabelling r;
  r.new_vertex_of.resize(mesh.vertex_count());
  std::iota(r.new_vertex_of.begin(), r.new_vertex_of.end(), 0u);
  shuffle(r.new_vertex_of, rng);
  r.new_hex_of.resize(mesh.hex_count());
  std::iota(r.new_hex_of.begin(), r.new_hex_of.end(), 0u);
  shuffle(r.new_hex_of, rng);
  r.rotation_of.resize(mesh.hex_count());
  for (auto& rot : r.rotation_of) rot = static_cast<std::uint8_t>(rng.below(24));

  HexMesh out;
  out.coords.resize(mesh.coords.size());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    for (int c = 0; c < 3; ++c) out.coords[3 * r.new_vertex_of[v] + c] = mesh.coords[3 * v + c];
  }
  out.hex_vertices.resize(mesh.hex_vertices.size());
  const auto& rotations = cube_rotations();
  for (std::size_t h = 0; h < mesh.hex_count(); ++h) {
    const std::size_t nh = r.new_hex_of[h];
    const auto& p = rotations[r.rotation_of[nh]];
    for (int i = 0; i < 8; ++i) out.hex_vertices[8 * nh + i] = r.new_vertex_of[mesh.hex_vertices[8 * h + p[i]]];
  }
  if (used) *used = std::move(r);
  return out;
}

}  // namespace hexproof::generators
