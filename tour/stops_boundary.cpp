// Boundary constraints: a feature surface should be captured by one sheet (the layer of hexes
// under it) and a feature curve by one chord; a local pillow that reaches the boundary splits each
// surface it touches between two and leaves a curve it touches without a chord on one edge; a
// grid pressed into a cylinder has a smooth rim curve followed by four chords in turn.
#include "tour/stops.h"

#include <cmath>
#include <utility>
#include <vector>

#include "generators/grid.h"
#include "generators/pillow.h"
#include "tour/highlight_helpers.h"

using namespace hexproof::generators;

namespace hexproof::tour {
namespace {

// A 4 x 4 x 1 grid over [-1, 1]^2 x [0, 1] with each layer's square mapped onto the unit disk
// (x sqrt(1 - y^2/2), y sqrt(1 - x^2/2): the square's sides land on the circle). The four
// corners of the square flatten to 180-degree turns on a smooth cylinder wall.
HexMesh grid_in_cylinder() {
  HexMesh m = make_grid(4, 4, 1);
  for (std::size_t v = 0; v < m.coords.size(); v += 3) {
    const double x = m.coords[v] / 2.0 - 1.0, y = m.coords[v + 1] / 2.0 - 1.0;
    m.coords[v] = x * std::sqrt(1.0 - y * y / 2.0);
    m.coords[v + 1] = y * std::sqrt(1.0 - x * x / 2.0);
  }
  return m;
}

// The first feature curve whose capture meets `pred`, highlighted; nothing when none does.
template <class Pred>
Highlight first_curve_where(const Analysis& an, Pred pred) {
  Highlight h;
  const auto& curves = an.constraints().curves;
  for (std::uint32_t c = 0; c < curves.size(); ++c) {
    if (pred(curves[c])) {
      h.feature_kind = "curve";
      h.feature_index = c;
      break;
    }
  }
  return h;
}

}  // namespace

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

Stop curve_capture_stop() {
  Stop s;
  s.name = "curve-capture";
  std::vector<std::uint8_t> edge_hex(16, 0);
  edge_hex[13] = 1;  // hex (1, 1, 1) of a 4 x 2 x 2 grid: the second along the top back edge y = z = 2
  s.mesh = pillow(make_grid(4, 2, 2), edge_hex);
  s.text = {
      "Boundary constraints: one chord along each feature curve",
      "A feature curve should be followed by one chord; a pillow touching the curve leaves one edge without a "
      "chord and cuts the chord's run in two.",
      {"Where two feature surfaces meet in a feature curve, the two layers of hexes that capture them cross: their "
       "crossing is a chord, a column of hexes running along the curve. [SJ08] asks for such chords all along every "
       "curve; hexproof counts the curve as captured when every edge has one and each chord covers one unbroken "
       "run of the curve.",
       "In a plain box each of the 12 edges is followed by the corner column along it. Here the second hex along "
       "one top edge of a 4 x 2 x 2 grid is pillowed (22 hexes). On that edge's second mesh edge both boundary "
       "quads now belong to pillow hexes, so both sides are captured by the same sheet, the pillow: no chord lies "
       "on one sheet twice, the edge is uncaptured, and the column's chord follows the curve on edges 1, 3 and 4 "
       "only, in two runs. The other 11 curves keep their single chord."},
      "The highlighted curve (red-orange) and the one chord that follows it (the polyline through its 6 hexes' "
      "centres, bending through the pillow); the panel says 1 uncaptured edge and \"one run each: no\".",
      "In the Constraints panel click another curve, say curve 0: one chord, no gap, a ✓.",
      "[SJ08] §3.1.4"};
  s.highlight = [](const Analysis& an) {
    return first_curve_where(an, [](const CurveCapture& c) { return !c.satisfied(); });
  };
  return s;
}

Stop curve_chords_stop() {
  Stop s;
  s.name = "curve-chords";
  s.mesh = grid_in_cylinder();
  s.text = {
      "Boundary constraints: one curve, several chords",
      "A grid pressed into a cylinder: the round top edge is one feature curve, yet four different chords follow "
      "it, one per side of the grid.",
      {"The previous stop broke a curve's chord with a pillow. Here nothing is broken, yet the curve is not "
       "followed by one chord either. A 4 x 4 x 1 grid is bent so that its square outline becomes a circle: the "
       "wall is smooth (each quad turns 21 to 24 degrees from the next, under the 30-degree feature angle), so "
       "the top rim is one closed feature curve of 16 edges, and so is the bottom rim.",
       "Along the rim the top quads all belong to the grid's one horizontal layer, but the wall quads belong to "
       "four different layers: the outer layers of the grid along x and along y, one per side of the old square. "
       "Each rim edge's chord is where the horizontal layer meets the layer of its wall quad, so the curve is followed by four chords in "
       "turn, each along one side for 4 edges. hexproof accepts it (every edge has a chord and each chord covers "
       "one unbroken run), but [SJ08] would rather see one chord round the whole curve: that needs an O-grid, "
       "where a ring of hexes runs round the wall."},
      "The highlighted rim (red-orange) and its four chords, one colour each, each the polyline through the "
      "centres of the 4 hexes along one side, halfway up the wall; the panel lists 4 chords, no uncaptured edge, "
      "and one run each.",
      "In the Constraints panel click the wall surface: it is captured by four sheets, where a cylinder meshed as "
      "an O-grid needs one.",
      "[SJ08] §3.1.3, §3.1.4"};
  s.highlight = [](const Analysis& an) {
    return first_curve_where(an, [](const CurveCapture& c) { return c.chords.size() > 1; });
  };
  return s;
}

}  // namespace hexproof::tour
