// Small meshes built by hand for tests, each with a comment saying what is special about it.
#pragma once

#include <filesystem>
#include <string>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::testing {

// One unit cube.
HexMesh single_hex();
// A ring of `n` >= 3 hexes around the z axis (a solid torus with square cross-section made
// of n blocks): interior edges none, every hex has two face neighbours.
HexMesh hex_ring(int n);
// Two hexes glued along two faces (a doublet): they share a valence-2 interior edge.
HexMesh doublet();

// Where the shipped corpus lives (corpus/ in the source tree).
std::filesystem::path shipped_corpus();
// The shared corpus (../shared/corpus), which may be absent on a fresh clone.
std::filesystem::path shared_corpus();
bool shared_corpus_present();

// Writes text to a fresh file in the test's temporary folder and returns the path.
std::filesystem::path write_temp(const std::string& name, const std::string& text);

}  // namespace hexproof::testing
