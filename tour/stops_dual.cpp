// The first stops: the dual of a grid, and the three sheet operations that insert or remove one
// sheet (pillowing, dicing, extraction), each on the smallest mesh that shows it.
#include "tour/stops.h"

#include <string>
#include <vector>

#include "reference/dual/fine_dual.h"
#include "reference/topology/topology.h"

#include "generators/dice.h"
#include "generators/extract.h"
#include "generators/grid.h"
#include "generators/pillow.h"
#include "generators/revolve.h"
#include "tour/highlight_helpers.h"

using namespace hexproof::generators;

namespace hexproof::tour {
namespace {

// The 2 x 2 x 2 grid with one padding layer: 8 hexes inside, 24 in the layer (one per
// boundary quad), 7 base-complex components (the inner block and one slab per side).
HexMesh padded_cube() { return pad(make_grid(2, 2, 2)); }

// The padded cube with the sheet of its outer edge (0,0,0)-(1,0,0) (vertices 0 and 1: pad keeps
// the grid's vertex ids) diced into three.
HexMesh diced_cube() {
  const HexMesh padded = padded_cube();
  const Topology topo = Topology::build(padded);
  std::vector<std::uint8_t> flags(FineDual::build(topo).sheet_count(), 0);
  flags[sheet_of_edge(padded, 0, 1)] = 1;
  return dice(padded, 3, flags);
}

// Why extraction refuses the self-intersecting sheet of a revolved square with one quarter turn.
std::string refused_extraction() {
  const HexMesh turned = revolve_square(2, 8, 1);
  try {
    (void)extract_sheet(turned, turned.hex_vertices[0], turned.hex_vertices[1]);
  } catch (const ExtractionRefused& e) {
    return e.what();
  }
  return "";  // tour_test checks that it is refused
}

}  // namespace

Stop grid_stop() {
  Stop s;
  s.name = "grid";
  s.mesh = make_grid(3, 3, 3);
  s.text = {
      "A grid: sheets are layers, chords are columns",
      "In a structured grid each layer of hexes is one sheet and each column one chord; a hex is where three sheets "
      "cross.",
      {"Put a point in every hex and join the points of hexes that share a face: that is the dual of the mesh. The "
       "hexes between two neighbouring grid planes form one sheet, and the dual of that layer is a surface crossing "
       "all its edges. This 3 x 3 x 3 grid has three layers in each of its three directions: 9 sheets.",
       "Two sheets of different directions cross along a chord, the dual of one column of hexes (9 columns per "
       "direction, 27 chords), and three sheets of the three directions cross at a single point, the dual of the hex "
       "they share. So a hex is a triple crossing, a face a piece of chord, an edge a piece of sheet.",
       "Nothing inside the grid is singular, so its base complex is one block. The explorer draws base-complex "
       "sheets: here the three sheets of that block, one per direction, crossing at its centre."},
      "The three dark-edged surfaces of mid-quads: the fine sheets of the middle hex, one per direction, crossing "
      "at its centre. Behind them, the coloured squares of the block's three base-complex sheets.",
      "Click one square (or its line in the sheet list): it stays alone and the panel says it visits 1 component; "
      "then click an off-diagonal disk of the matrix to see two directions together.",
      "[SJ08] §2.1"};
  s.highlight = [](const Analysis& an) {
    // Hex 13 is the middle one: its three sheets, and the base-complex sheets of its block.
    const FineDual& d = an.fine_dual();
    return Highlight{
        sorted_unique({sheet_through_hex(an, 13, 0), sheet_through_hex(an, 13, 1), sheet_through_hex(an, 13, 2)}), "",
        sorted_unique({d.sheet_of_slot(HexId(13), 0), d.sheet_of_slot(HexId(13), 1), d.sheet_of_slot(HexId(13), 2)})};
  };
  return s;
}

Stop pillow_stop() {
  Stop s;
  s.name = "pillow";
  s.mesh = padded_cube();
  s.text = {
      "Pillowing: a new sheet along the boundary",
      "Pillowing the whole mesh wraps it in one new sheet; the cube's singular edges move from the boundary inside.",
      {"Pillowing inserts a sheet around a chosen set of hexes (the shrink set): the faces between the set and the "
       "rest are pulled apart and one new hex fills the gap behind each of them. Here the shrink set is the whole "
       "2 x 2 x 2 grid and the faces are its 24 boundary quads, so 24 hexes are added (32 in all) and the new sheet "
       "is a closed layer just under the boundary.",
       "In the grid, the 12 edges of the box were singular (boundary edges in only one hex). After pillowing each "
       "box edge lies in two hexes and is regular; the singular edges are now inside, along the inner cube's edges "
       "(three hexes each) and along the 8 diagonals from its corners to the box corners. They cut the mesh into 7 "
       "base-complex components: the inner block and one slab per side.",
       "Pillowing is how meshing methods remove doublets and give every boundary edge a better valence."},
      "The surface of mid-quads just under the boundary: the pillow sheet, closed like the boundary. The "
      "highlighted base-complex sheet is its coarse form: it visits the six slabs, never the inner block.",
      "Tick \"main sheets only\" and step through the cover with ▶: which sheets does it need to reach all 7 "
      "components?",
      "[SJ08] §3.2.1.1"};
  s.highlight = [](const Analysis& an) {
    // Hex 0 is a grid hex (pillowing keeps the old hexes first): the pillow sheet is the one
    // sheet that does not visit its component.
    const std::uint32_t inner = an.base_complex().component_of_hex(HexId(0)).value;
    Highlight h;
    const auto& sheets = an.sheets().sheets();
    for (std::uint32_t i = 0; i < sheets.sheet_count(); ++i) {
      bool visits_inner = false;
      for (std::uint32_t c : sheets.components(SheetId(i)).raw()) visits_inner = visits_inner || c == inner;
      if (!visits_inner) h.sheets.push_back(i);
    }
    for (std::uint32_t f = 0; f < an.fine_dual().sheet_count(); ++f) {
      if (an.fine_dual().sheet(f).closed) h.fine_sheets.push_back(f);  // the pillow sheet
    }
    return h;
  };
  return s;
}

Stop dice_stop() {
  Stop s;
  s.name = "dice";
  s.mesh = diced_cube();
  s.text = {
      "Dicing: one sheet becomes three",
      "Dicing copies a sheet k times side by side; hexes multiply but the base complex stays the same.",
      {"Dicing splits every hex a sheet crosses into k thinner hexes across the sheet, so the sheet is replaced by k "
       "parallel copies of itself. This is the padded cube of the pillowing stop with one of its x sheets diced "
       "three times: that sheet crossed 12 hexes (4 of the inner grid and 8 of the padding), which become 36, so the "
       "mesh grows from 32 to 56 hexes and from 7 to 9 sheets.",
       "The copies run parallel to the old sheet and never cross it, so no edge changes its valence: the singular "
       "curves, and with them the base complex (7 components, 4 base-complex sheets, the same matrix), are exactly "
       "those of the padded cube. Only the components the diced sheet crosses got more hexes.",
       "Dicing is how a coarse mesh with the right structure is refined into a fine one without changing that "
       "structure."},
      "The three parallel layers of mid-quads: the fine copies side by side. The highlighted base-complex sheet "
      "holds all three; its components are lit, and they are the ones that gained hexes.",
      "Compare the summary with the pillow stop's: every base-complex number is the same, only the hex, sheet and "
      "chord counts differ.",
      "[SJ08] §3.2.1.2"};
  s.highlight = [](const Analysis& an) {
    const HexMesh& m = an.mesh();
    const std::uint32_t a = vertex_at(m, 1.0 / 3.0, 0, 0), b = vertex_at(m, 2.0 / 3.0, 0, 0);
    return Highlight{{sheet_along_edge(an, 0, a)},
                     "",
                     sorted_unique({fine_sheet_along_edge(an, 0, a), fine_sheet_along_edge(an, a, b),
                                    fine_sheet_along_edge(an, b, 1)})};
  };
  return s;
}

Stop extract_stop() {
  Stop s;
  s.name = "extract";
  HexMesh diced = diced_cube();
  // The middle copy: its edge on the box edge y = z = 0 collapses to x = 1/2.
  s.mesh = extract_sheet(diced, vertex_at(diced, 1.0 / 3.0, 0, 0), vertex_at(diced, 2.0 / 3.0, 0, 0));
  s.text = {
      "Sheet extraction: dicing undone, and a refusal",
      "Extraction collapses a sheet onto one side; it undoes dicing, but refuses a sheet that crosses itself.",
      {"Extracting a sheet collapses every edge the sheet crosses to a point (its middle), so the sheet's hexes "
       "flatten and disappear. Here one of the three copies made by the dicing stop is extracted: its 12 hexes go, "
       "leaving 44 hexes and 8 sheets, and again the base complex does not change.",
       "Extraction is refused when the collapse would break the mesh. On the revolved square with a quarter turn "
       "(a later stop), the sheet of a radial edge crosses itself, and hexproof says: \"" +
           refused_extraction() + "\".",
       "Insertion (pillowing, dicing) and extraction together let a mesher change the sheet arrangement one sheet "
       "at a time."},
      "The two layers of mid-quads: the copies left. The highlighted base-complex sheet now holds two instead of "
      "three.",
      "Select the highlighted sheet's diagonal square in the matrix: its c_i is the same as in the dicing stop.",
      "[SJ08] §3.2.3.1"};
  s.highlight = [](const Analysis& an) {
    const std::uint32_t half = vertex_at(an.mesh(), 0.5, 0, 0);
    return Highlight{{sheet_along_edge(an, 0, half)},
                     "",
                     sorted_unique({fine_sheet_along_edge(an, 0, half), fine_sheet_along_edge(an, half, 1)})};
  };
  return s;
}

}  // namespace hexproof::tour
