// Boundary constraints: a feature surface should be captured by one sheet (the layer of hexes
// under it); a local pillow that reaches the boundary splits each surface it touches between two.
#include "tour/stops.h"

#include <utility>
#include <vector>

#include "generators/grid.h"
#include "generators/pillow.h"
#include "tour/highlight_helpers.h"

namespace hexproof::tour {

Stop surface_capture_stop() {
  Stop s;
  s.name = "surface-capture";
  std::vector<std::uint8_t> corner(27, 0);
  corner[26] = 1;  // the hex at the corner (3, 3, 3) of a 3 x 3 x 3 grid, the one facing the first view
  s.mesh = pillow(make_grid(3, 3, 3), corner);
  s.text = {
      "Boundary constraints: one sheet per feature surface",
      "A feature surface should be captured by one sheet; pillowing one corner hex splits each of the three faces "
      "at that corner between two.",
      {"Each flat face of a box is a feature surface (the boundary turns sharply at its edges), and [SJ08] asks "
       "that the quads of a feature surface all belong to hexes of one sheet, the layer just under it: then the "
       "surface is captured, and moving the sheet moves the surface cleanly.",
       "In a grid it is so: each face is captured by its outer layer. Here the hex at one corner of a 3 x 3 x 3 grid "
       "is pillowed on all six of its faces (33 hexes). The new sheet reaches the boundary, so on each of the three "
       "faces at that corner one quad now belongs to the pillow sheet and eight to the old layer: those three "
       "surfaces are captured by two sheets each, the three far faces still by one."},
      "The four highlighted surfaces of mid-quads: the small closed-looking pillow sheet at the corner and the "
      "three outer layers it cuts into; the summary's boundary constraints line says 3 surfaces by several.",
      "Compare with the grid stop: there every face is captured by one layer (its summary says 6/6).",
      "[SJ08] §3.1.2, §3.1.3"};
  s.highlight = [](const Analysis& an) {
    std::vector<std::uint32_t> fine;
    for (const SurfaceCapture& c : an.constraints().surfaces) {
      if (c.sheets.size() > 1) fine.insert(fine.end(), c.sheets.begin(), c.sheets.end());
    }
    return Highlight{{}, "", sorted_unique(std::move(fine))};
  };
  return s;
}

}  // namespace hexproof::tour
