// Grafting ([SJ08] §3.2.2.2): capturing a closed curve on the meshed boundary with a new
// sheet, so that a branch mesh could later be attached inside it. The curve is given as the
// region it encloses: the boundary quads whose centroid lies in a box or ball. The hexes owning
// those quads form the shrink set, and it is pillowed without its boundary quads, so the new
// sheet runs under the region and meets the boundary in one loop around it (offset from the
// region's outline by one layer of new boundary quads). With the sheets already under the
// boundary, that loop is the chord that captures the curve.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "generators/pillow.h"
#include "reference/mesh/hex_mesh.h"

namespace hexproof::generators {

// Flags the hexes with a boundary quad whose centroid is in the box {x0, y0, z0, x1, y1, z1}.
std::vector<std::uint8_t> hexes_under_boundary_box(const HexMesh& mesh, const std::array<double, 6>& box);
// The same for the ball of centre c and radius r.
std::vector<std::uint8_t> hexes_under_boundary_ball(const HexMesh& mesh, const std::array<double, 3>& centre,
                                                    double radius);

// The pillow of `shrink` without its boundary quads (copies of boundary vertices slide along the
// boundary, so the domain keeps its shape). Throws UsageError when the shrink set is
// empty or holds every hex.
HexMesh graft(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink, double inset = 0.25, int smooth_passes = 0);

}  // namespace hexproof::generators
