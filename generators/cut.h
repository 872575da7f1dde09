// Mesh cutting (seed 001 section 3.2.2.1): capturing a closed surface inside an existing mesh
// with a new sheet. The hexes whose centroid lies inside the surface form the shrink set; it is
// pillowed (without its quads on the mesh boundary, so the new sheet ends there); then the
// vertices of the quads between the pillow and the rest (the interface) are moved onto the
// surface, their inner copies following, so that the new sheet's outer quads approximate the
// surface. A move that would invert or flatten a hex is halved, and finally dropped, for the
// vertices of that hex: the geometry always stays valid and the report says how many vertices
// did not reach the surface.
//
// This is the one-sheet form of the method; the seed also dices the pillow into two sheets and
// moves the quads between them, which gives the same captured quads one layer further in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "generators/surfaces.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof {

struct CutOptions {
  double inset = 0.25;     // pillow inset (pillow.h)
  int smooth_passes = 2;   // untangling-safe Laplacian passes over the inner copies afterwards
  int backoff_rounds = 6;  // halvings of a failing move before it is dropped
};

struct CutResult {
  HexMesh mesh;
  std::size_t shrink_hexes = 0;                   // hexes with their centroid inside the surface
  std::size_t interface_quads = 0;                // = new hexes
  std::size_t interface_vertices = 0;             // vertices of those quads
  std::size_t projected = 0;                      // moved all the way onto the surface
  std::size_t partly_projected = 0;               // moved part of the way (a full move inverted a hex)
  std::size_t not_projected = 0;                  // left where they were (every tried move inverted a hex)
  std::size_t on_mesh_boundary = 0;               // interface vertices on the mesh boundary, kept there
  std::vector<std::uint32_t> projected_vertices;  // ids of the fully projected vertices
};

// Flags the hexes whose centroid is strictly inside the closed surface (CGAL
// Side_of_triangle_mesh; centroids on the surface count as outside).
std::vector<std::uint8_t> hexes_inside_surface(const HexMesh& mesh, const TriangleSurface& surface);

// Throws std::invalid_argument when no hex centroid, or every one, is inside the surface, or
// the mesh is not manifold.
CutResult cut(const HexMesh& mesh, const TriangleSurface& surface, const CutOptions& options = {});

}  // namespace hexproof
