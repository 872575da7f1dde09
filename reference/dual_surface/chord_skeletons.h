// The 1D skeleton of each chord of a dual surface ([Xu18] §3.1): the polyline through
// the midpoints of the chord's parallel links, in the order the chord passes them. In a 2D
// component where the chord has exactly two parallel links the skeleton joins their midpoints;
// where it has more (a component that is not a simple block) it runs through the component's
// centre to each of them. Segments are then chained into maximal polylines.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/common/csr.h"
#include "reference/dual_surface/polygon_surface.h"
#include "reference/dual_surface/quad_base_complex.h"
#include "reference/sheets/base_complex_sheets.h"

namespace hexproof {

struct ChordSkeletons {
  std::vector<double> points;             // 3 per point
  detail::Csr<std::uint32_t> lines;       // per polyline, its points in order
  std::vector<std::uint32_t> line_chord;  // per polyline
  std::vector<std::uint8_t> line_closed;  // per polyline: 1 when it closes on itself
};

ChordSkeletons chord_skeletons(const PolygonSurface& surface, const QuadBaseComplex& complex,
                               const QuadChords& chords);

}  // namespace hexproof
