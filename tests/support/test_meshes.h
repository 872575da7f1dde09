// Small meshes built by hand for tests, each with a comment saying what is special about it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::testing {

// One unit cube.
HexMesh single_hex();
// A ring of `n` >= 3 hexes around the z axis (a solid torus with square cross-section made
// of n blocks): interior edges none, every hex has two face neighbours.
HexMesh hex_ring(int n);
// Two hexes glued along two faces (a doublet): they share a valence-2 interior edge.
HexMesh doublet();

// --- Added for the validator tests -------------------------------------------------------------

// `m` moved by (dx, dy, dz).
HexMesh translated(HexMesh m, double dx, double dy, double dz);
// The disjoint union of a and b (b's vertices and hexes after a's), except that each pair
// (vertex of a, vertex of b) in `identify` becomes one vertex: b's copy is dropped and a's used.
HexMesh glued(const HexMesh& a, const HexMesh& b, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& identify);
// Two unit cubes touching at one corner (cube 0's vertex 6 is cube 1's vertex 0): a pinched
// boundary vertex. Straight-edged and positively oriented.
HexMesh cubes_sharing_vertex();
// Two unit cubes touching along one edge (cube 0's edge {2,6} is cube 1's edge {0,4}): a
// boundary edge in four boundary faces whose fan is two chains. Straight-edged and positive.
HexMesh cubes_sharing_edge();
// The unit cube with two more cubes stacked below its bottom face {0,1,2,3}, all three using
// that same face.
HexMesh three_hexes_on_one_face();

// The star of one vertex built from its link: vertex 0 is the centre; each link triangle
// becomes one hex with its corner 0 at the centre and corners 1, 3, 4 at the ends of the mesh
// edges for the triangle's link vertices; each link edge becomes the face through the centre
// and its two link vertices, and its fourth vertex is shared by the triangles on that link edge.
// A consistently oriented link gives a consistently oriented star. Coordinates are all zero:
// for combinatorial tests only.
struct LinkTriangle {
  std::array<std::uint32_t, 3> vertices;  // link vertices (mesh edges at the centre)
  // Link edge labels, edge k joining vertices k and k+1; kByEnds labels it by its two ends, so
  // that two link edges with the same ends are the same unless labelled apart.
  std::array<std::uint32_t, 3> edges{kByEnds, kByEnds, kByEnds};
  static constexpr std::uint32_t kByEnds = 0xFFFFFFFFu;
};
HexMesh star_from_link(const std::vector<LinkTriangle>& link);
// Consistently oriented links: the octahedron (the link of an interior grid vertex), and a
// 7-vertex torus (Moebius's triangulation, 14 triangles).
std::vector<LinkTriangle> octahedron_link();
std::vector<LinkTriangle> torus_link();

// The source tree, and the shipped corpus in it (corpus/). The paths are compiled into
// test_meshes.cpp alone, so that the test files compile to the same objects in any checkout.
std::filesystem::path source_dir();
std::filesystem::path shipped_corpus();
// The shared corpus (../shared/corpus), which may be absent on a fresh clone.
std::filesystem::path shared_corpus();
bool shared_corpus_present();
// Every mesh file (.mesh, .vtk, .vtu, .ovm) below `dir`, sorted; empty when `dir` is absent.
std::vector<std::filesystem::path> corpus_meshes(const std::filesystem::path& dir);

// Writes text to a fresh file in the test's temporary folder and returns the path.
std::filesystem::path write_temp(const std::string& name, const std::string& text);

}  // namespace hexproof::testing
