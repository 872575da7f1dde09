// The twisted stops: a square cross-section revolved around an axis, turning by a quarter or a
// half turn on the way round, so that sheets come back to themselves crossed or flipped.
#include "tour/stops.h"

#include "generators/revolve.h"
#include "tour/highlight_helpers.h"

using namespace hexproof::generators;

namespace hexproof::tour {
namespace {

// The self-intersecting (or non-orientable) fine sheets, and the base-complex sheets through
// their hexes along the same axes (none on these rings: their long directions have no links).
Highlight twisted_sheets(const Analysis& an, bool moebius) {
  const FineDual& d = an.fine_dual();
  std::vector<std::uint32_t> out, fine;
  for (std::uint32_t f = 0; f < d.sheet_count(); ++f) {
    if (moebius ? !d.sheet(f).orientable : d.sheet(f).self_intersecting()) fine.push_back(f);
  }
  for (std::uint32_t h = 0; h < an.mesh().hex_count(); ++h) {
    for (int axis = 0; axis < 3; ++axis) {
      const DualSheet& s = d.sheet(d.sheet_of_slot(HexId(h), axis));
      if (!(moebius ? !s.orientable : s.self_intersecting())) continue;
      const std::uint32_t bc_sheet = sheet_through_hex(an, h, axis);
      if (bc_sheet != BaseComplexSheets::kNone) out.push_back(bc_sheet);
    }
  }
  return Highlight{sorted_unique(out), "", fine};
}

}  // namespace

Stop quarter_turn_stop() {
  Stop s;
  s.name = "quarter-turn";
  s.mesh = revolve_square(2, 8, 1);
  s.text = {
      "A self-intersecting sheet: a quarter turn",
      "A 2 x 2 square swept around a ring while turning a quarter turn: its four long sheets join into one that "
      "crosses itself.",
      {"Without the turn this ring has 8 sheets across it (one per step) and 4 running around it, two radial and two "
       "vertical layers. Turning the square by 90 degrees on the way round glues the end of each radial layer to the "
       "start of a vertical one, and after four rounds the layer is back: the four are one sheet.",
       "That sheet crosses itself: it passes through every hex of the ring twice, once radially and once "
       "vertically. The hexes are still perfectly good; what changes is that the sheet cannot be extracted (stop 4) "
       "or treated as a layer with two sides.",
       "The ring has no singular vertex, so its base complex is one block, and its one base-complex sheet is the "
       "one across the ring: the crossing shows only in the fine dual."},
      "The surface of mid-quads: the one fine sheet the four layers became; every hex holds two of its quads, "
      "crossing.",
      "Read the summary's dual line (9 sheets, 1 self-intersecting), then set clip z at 0.5 to see the crossing "
      "inside each hex.",
      "[SJ08] §2.1, [Xu18] §3.1"};
  s.highlight = [](const Analysis& an) { return twisted_sheets(an, false); };
  return s;
}

Stop half_turn_stop() {
  Stop s;
  s.name = "half-turn";
  s.mesh = revolve_square(1, 8, 2);
  s.text = {
      "A Moebius sheet: a half turn",
      "A one-cell square swept around a ring with a half turn: each long layer comes back upside down, and its "
      "sheet is a Moebius band.",
      {"Here the cross-section is a single cell, so the ring has one radial and one vertical long layer (and 8 "
       "sheets across it, one per step). The half turn brings the square back rotated by 180 degrees: each long "
       "layer is glued to itself with its two sides swapped, and its dual surface is a Moebius band.",
       "Nothing is wrong with the hexes; the mesh is valid. A one-sided sheet is a legal sheet of the dual, but it "
       "has no inside and outside, so it cannot be the sheet that pillowing inserts."},
      "The two surfaces of mid-quads: each a Moebius band, neither crossing itself (the summary's dual line: 10 "
      "sheets, 0 self-intersecting).",
      "Set clip z at 0.5 and follow the radial band around the ring: it comes back with its sides swapped.",
      "[SJ08] §2.1, [Xu18] §3.1"};
  s.highlight = [](const Analysis& an) { return twisted_sheets(an, true); };
  return s;
}

}  // namespace hexproof::tour
