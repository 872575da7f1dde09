// The dual surface of a base-complex sheet ([Xu18] §3.1, "Dual"): the mid-surface of
// the sheet as a polygon mesh with one face per visit (component, direction) of the sheet and
// one vertex per link of the sheet, placed on the link (docs/definitions.md, "Dual surfaces"),
// and one edge per patch that a face crosses.
// A face has one corner per block edge of its direction (block_occurrences.h), in the cyclic
// order in which consecutive block edges share a block face, so a block glued to itself gives
// a quad with a repeated vertex rather than a triangle; two faces share an edge exactly when
// their components share the patch holding that edge.
//
// Where the sheet passes a component through two or three directions, its faces there cross
// each other along a segment (the sheet's self-intersection). The faces are kept as they are
// and each crossing is counted: in the surface as drawn, four half-faces meet along it, a
// non-manifold edge.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reference/base_complex/base_complex.h"
#include "reference/dual_surface/polygon_surface.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/sheets/base_complex_sheets.h"

namespace hexproof {

struct DualSurface {
  SheetId sheet{0};
  PolygonSurface surface;
  std::vector<LinkId> vertex_link;            // the base-complex link of each surface vertex
  std::vector<ComponentId> face_component;    // the base-complex component of each surface face
  std::vector<std::uint32_t> face_direction;  // the component direction of each face (0..2)
  std::uint32_t visits = 0;                   // (component, direction) visits of the sheet
  std::uint32_t crossings = 0;                // pairs of faces crossing inside one component
  // Visits whose links do not close up into one cycle through shared patches (components that
  // are not blocks): they get no face and are listed here, never silently dropped.
  std::vector<ComponentId> unordered_components;

  // Non-manifold edges of the surface as drawn: the crossings plus edges of more than two faces.
  std::size_t non_manifold_edges() const { return crossings + surface.non_manifold_edge_count(); }
};

// Point on a base-complex link: the arc-length midpoint of an open link; on a closed link, its
// vertex nearest to `reference` (first such vertex in walking order).
Point3 link_point(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc, LinkId link,
                  const Point3& reference);

// What every dual surface needs of each base-complex link, computed once for all sheets (in
// parallel, link by link, in id order): its index in the links of its sheet (kNone for a link
// in no sheet), so that a surface numbers its vertices without a search, and the point of an
// open link (link_point; a closed link's point depends on its sheet and is left to it).
struct SheetLinkTable {
  std::vector<std::uint32_t> position;
  std::vector<Point3> open_point;
};
SheetLinkTable sheet_link_table(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc,
                                const BaseComplexSheets& sheets);

// `links` is sheet_link_table(mesh, topo, bc, sheets).
DualSurface build_dual_surface(const HexMesh& mesh, const Topology& topo, const BaseComplex& bc,
                               const BaseComplexSheets& sheets, SheetId sheet, const SheetLinkTable& links);

}  // namespace hexproof
