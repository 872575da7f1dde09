// Checks that name a likely *cause* of other failures rather than a failure of their own
// (warnings): distinct vertex ids at one point (a tool that wrote many new vertices at (0,0,0)
// makes the hexes using them inverted), and, against the input a tool was given (fuzz),
// vertices far outside the input's bounding box and boundary vertices moved off the input's
// boundary. Definitions in docs/definitions.md ("Cause checks").
#pragma once

#include <array>

#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"
#include "validators/validation_report.h"

namespace hexproof::validators {

// `coincident_vertices` (vertices used by a hex at exactly the point of a used vertex of lower
// id) and `hex_at_coincident_vertices` (hexes with such a corner). Registered in validate().
void add_cause_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report);

struct Box3 {
  std::array<double, 3> lo{}, hi{};
  double diagonal() const;
};
// The bounding box of the vertices used by a hex (or of all points for a point list).
Box3 bounding_box(const std::vector<double>& coords);

// `vertex_far_outside_input`: vertices farther than one box diagonal from `input_box`.
CheckResult far_outside_check(const HexMesh& output, const Box3& input_box);

// `boundary_vertex_off_input_boundary`: boundary vertices of `output` farther than 1e-6 box
// diagonals from every boundary quad of `input` (each split into two triangles).
CheckResult moved_boundary_check(const HexMesh& output, const Topology& output_topo, const HexMesh& input,
                                 const Topology& input_topo);

}  // namespace hexproof::validators
