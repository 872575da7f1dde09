// Quality constraints on the sheets ([SJ08] §3.1.6.1): a grid bent into a trapezoid, whose rows
// of hexes are keystoned and whose outer column meets the boundary obliquely.
#include "tour/stops.h"

#include "generators/grid.h"
#include "tour/highlight_helpers.h"

using namespace hexproof::generators;

namespace hexproof::tour {
namespace {

// The 3 x 2 x 1 grid with x stretched by 1 + y / 2: the side y = 0 is 3 long, y = 2 is 6 long.
HexMesh trapezoid() {
  HexMesh m = make_grid(3, 2, 1);
  for (std::size_t v = 0; v < m.coords.size(); v += 3) m.coords[v] *= 1.0 + m.coords[v + 1] / 2.0;
  return m;
}

}  // namespace

Stop keystone_stop() {
  Stop s;
  s.name = "keystone";
  s.mesh = trapezoid();
  s.text = {
      "Quality: keystoned hexes and a sheet meeting the boundary obliquely",
      "Widening a grid into a trapezoid makes its rows of hexes keystoned and tilts its outer column, which then "
      "meets the boundary at 39 degrees instead of 90.",
      {"The ideal hex mesh is a box of cubes: its sheets are flat, parallel and meet at right angles. [SJ08] turns "
       "this into quality constraints on the sheets: keep them orthogonal to each other, keep them flat, and keep "
       "each layer equally thick. Here a 3 x 2 x 1 grid is widened along x as y grows (x times 1 + y/2): 6 hexes, "
       "6 fine sheets (3 base-complex sheets, as the title bar counts), still valid.",
       "Keystoning: the row of hexes along the narrow side has x edges 1 long on one side of its sheet and 1.5 on "
       "the other, a ratio of 2/3 (the next row 1.5 against 2, 3/4); a layer whose two sides differ in length "
       "bends its hexes into keystones.",
       "Obliquity: the outer column's sheet is tilted: its chords along y run 1.25 in x for every 1 in y, so the "
       "sheet crosses them, and the faces y = 0 and y = 2 it ends on, at atan(1/1.25) = 38.7 degrees. Its "
       "hexes are skewed, the cost [SJ08] attaches to sheets that do not meet orthogonally."},
      "The two highlighted fine sheets: the row along the narrow side (3 keystoned hexes) and the tilted outer "
      "column (2 skewed hexes). The summary's quality line gives the worst keystone ratio 0.6667 and the worst "
      "orthogonality 38.66 degrees.",
      "Click feature curve 0 in the Constraints panel: even this skewed box keeps every edge followed by one "
      "chord.",
      "[SJ08] §3.1.6.1"};
  s.highlight = [](const Analysis& an) {
    // Vertex ids of make_grid(3, 2, 1): (i, j, k) -> i + 4 (j + 3 k).
    // A sheet crosses the edges it is dual to: the row y in [0, 1] crosses the y edge 0-4, the outer
    // column x in [2, 3] (before the stretch) the x edge 2-3.
    const std::uint32_t row = fine_sheet_along_edge(an, 0, 4);
    const std::uint32_t column = fine_sheet_along_edge(an, 2, 3);
    return Highlight{{}, "", sorted_unique({row, column})};
  };
  return s;
}

}  // namespace hexproof::tour
