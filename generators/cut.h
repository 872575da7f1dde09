// Mesh cutting ([SJ08] §3.2.2.1): capturing a closed surface inside an existing mesh
// with new sheets. The hexes whose centroid lies inside the surface form the shrink set; it is
// pillowed (without its quads on the mesh boundary, so the new sheet ends there).
//
// Two sheets (the seed's form, the default): the pillow sheet is diced into two, and the
// middle vertices (of the quads between the two new sheets) move onto the surface; the
// interface vertex and its inner copy on either side are pushed, along the surface normal
// there, to stay a small gap outside and inside the surface (when they are not already), so
// that each side keeps a buffer layer and no old hex has to bend around the surface.
//
// One sheet: the interface vertices (of the quads between the pillow and the rest) themselves
// move onto the surface, their inner copies following; along re-entrant edges and corners of
// the shrink set the outside hexes there cannot follow, so fewer vertices get there.
//
// A move that would invert or flatten a hex is narrowed (the gap) and halved, and finally
// dropped, for the vertices of that hex: the geometry always stays valid and the report says
// how many vertices did not reach the surface.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "generators/surfaces.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

struct CutOptions {
  int layers = 2;          // new sheets: 2 (pillow diced, the middle quads on the surface) or 1
  double inset = 0.25;     // pillow inset (pillow.h)
  int smooth_passes = 2;   // untangling-safe Laplacian passes over the inner copies afterwards
  int backoff_rounds = 6;  // halvings of a failing move before it is dropped
};

struct CutResult {
  HexMesh mesh;
  std::size_t shrink_hexes = 0;        // hexes with their centroid inside the surface
  std::size_t interface_quads = 0;     // = new hexes per new sheet
  std::size_t interface_vertices = 0;  // vertices of those quads (= middle vertices with 2 layers)
  std::size_t projected = 0;           // moved all the way onto the surface
  std::size_t partly_projected = 0;    // moved part of the way (a full move inverted a hex)
  std::size_t not_projected = 0;       // left where they were (every tried move inverted a hex)
  std::size_t on_mesh_boundary = 0;    // interface vertices on the mesh boundary, kept there
  // Ids in `mesh` of the vertices moved all the way onto the surface: interface vertices with
  // one layer, middle vertices with two (increasing interface vertex order).
  std::vector<std::uint32_t> projected_vertices;
};

// Flags the hexes whose centroid is strictly inside the closed surface (CGAL
// Side_of_triangle_mesh; centroids on the surface count as outside).
std::vector<std::uint8_t> hexes_inside_surface(const HexMesh& mesh, const TriangleSurface& surface);

// The old hexes keep their ids, the new ones follow (one per interface quad, two with two
// layers). With two layers, interface vertices on the mesh boundary keep their place and so does their middle
// vertex (half way to the inner copy, which slides along the boundary). Throws
// UsageError when layers is not 1 or 2 or when no hex centroid, or every one, is inside
// the surface; InputError when the surface is not a closed manifold or the mesh is not manifold.
CutResult cut(const HexMesh& mesh, const TriangleSurface& surface, const CutOptions& options = {});

}  // namespace hexproof::generators
