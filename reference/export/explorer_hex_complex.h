// When the base complex is the mesh itself (every component one hex, every link one edge: fine
// octree meshes such as genus3.vtk, whose 45,176 hexes are 45,176 components), the page does not
// get the links' chains, the dual surfaces' vertices and polygons: it rebuilds them from each
// component's 8 corners (`component_corners`), as hex_complex_arrays does here
// (explorer/src/hex_complex.js). explorer_data.cpp sends the corners only when what this gives
// equals the analysis's arrays, element for element.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hexproof {

struct HexComplexArrays {
  std::vector<std::uint32_t> link_ends;         // per link its two ends (`points` ids), the lower first
  std::vector<std::uint32_t> dual_vertex_link;  // per sheet its links, increasing, sheet after sheet
  // Every sheet's polygons, sheet after sheet (CSR), as dual-vertex ids (positions in
  // dual_vertex_link); per polygon its component; per sheet its first polygon.
  std::vector<std::uint32_t> face_offsets{0}, face_points, face_component, sheet_faces{0};
};

// `corners`: 8 `points` ids per component (a hex, reference-cell order); `edge_link`: 12 per
// component, the link of each local edge (the page numbers the links by their ends' sorted
// pair, as Topology numbers edges). Sheets are the classes of links parallel in a hex, numbered
// by their smallest link; a sheet's polygons are its (hex, axis) pairs in that order, each the
// hex's 4 edges of the axis in cyclic order from the smallest link towards the smaller of its
// two neighbours (the dual surface's order, dual_surface.cpp).
HexComplexArrays hex_complex_arrays(std::span<const std::uint32_t> corners, std::span<const std::uint32_t> edge_link,
                                    std::size_t link_count);

}  // namespace hexproof
