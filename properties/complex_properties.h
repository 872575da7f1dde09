// Base-complex invariants beyond those of structure_properties.h: Euler characteristics of the
// mesh and its boundary, and how links, corners and components sit on the fine mesh. Each
// returns an empty string when it holds and a description of the first violation otherwise.
#pragma once

#include <string>

#include "reference/base_complex/base_complex.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof::properties {

// For a hex mesh of a compact 3-manifold with boundary: V - E + F - H equals half the Euler
// characteristic of its boundary surface, and every boundary component of an orientable
// (positively oriented) mesh has even Euler characteristic. Vertices used by no hex do not count.
std::string euler_volume_is_half_boundary(const Topology& topo);
// Every complex edge is in exactly one link; a link's edges form a chain (a cycle when closed)
// whose ends are corners and whose inner vertices are not.
std::string links_are_chains_between_corners(const Topology& topo, const BaseComplex& bc);
// Every irregular edge is a complex edge and every singular vertex is a corner.
std::string singularities_lie_on_the_complex(const Topology& topo, const SingularityGraph& sing, const BaseComplex& bc);
// Components are separated exactly by complex faces: an interior face outside the complex has
// the same component on both sides, and each component's hexes are face-connected without
// crossing a complex face.
std::string components_are_face_connected_cells(const Topology& topo, const BaseComplex& bc);

}  // namespace hexproof::properties
