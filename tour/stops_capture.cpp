// Capturing geometry with new sheets (cutting a grid by a sphere, grafting a loop on the
// boundary), and the coarse structure of [Xu18] on a polycube: base complex, its sheets, the
// main sheets and the matrix.
#include "tour/stops.h"

#include <vector>

#include "generators/cut.h"
#include "generators/graft.h"
#include "generators/grid.h"
#include "generators/polycube.h"
#include "generators/surfaces.h"
#include "tour/highlight_helpers.h"

using namespace hexproof::generators;

namespace hexproof::tour {
namespace {

// The fine sheets made of new hexes only (ids >= old_hexes): the sheets an insertion added.
std::vector<std::uint32_t> new_fine_sheets(const Analysis& an, std::uint32_t old_hexes) {
  std::vector<std::uint32_t> out;
  const FineDual& d = an.fine_dual();
  for (std::uint32_t s = 0; s < d.sheet_count(); ++s) {
    bool all_new = true;
    for (HexId h : d.sheet_hexes(s)) all_new = all_new && h.value >= old_hexes;
    if (all_new) out.push_back(s);
  }
  return out;
}

// The base-complex sheets all of whose components hold new hexes only.
std::vector<std::uint32_t> new_sheets(const Analysis& an, std::uint32_t old_hexes) {
  const BaseComplex& bc = an.base_complex();
  std::vector<std::uint8_t> old_component(bc.component_count(), 0);
  for (std::uint32_t h = 0; h < old_hexes; ++h) old_component[bc.component_of_hex(HexId(h)).value] = 1;
  std::vector<std::uint32_t> out;
  const BaseComplexSheets& sheets = an.sheets().sheets();
  for (std::uint32_t i = 0; i < sheets.sheet_count(); ++i) {
    bool all_new = true;
    for (std::uint32_t c : sheets.components(SheetId(i)).raw()) all_new = all_new && old_component[c] == 0;
    if (all_new) out.push_back(i);
  }
  return out;
}

// Both: what an insertion into a mesh of `old_hexes` hexes added.
Highlight inserted(const Analysis& an, std::uint32_t old_hexes) {
  return Highlight{new_sheets(an, old_hexes), "", new_fine_sheets(an, old_hexes)};
}

// The unit sphere scaled by 1.2 about the centre of the 4 x 4 x 4 grid: the centroids of the 8
// middle hexes are 0.87 from the centre, the next ones 1.66.
TriangleSurface centred_sphere() {
  TriangleSurface s = sphere_surface(2);
  for (double& c : s.points) c = 2.0 + 1.2 * c;
  return s;
}

}  // namespace

Stop cut_stop() {
  Stop s;
  s.name = "cut";
  s.mesh = cut(make_grid(4, 4, 4), centred_sphere()).mesh;
  s.text = {
      "Mesh cutting: two sheets capture a sphere",
      "Cutting a grid by a sphere pillows the hexes inside it twice; the quads between the two new sheets lie on "
      "the sphere.",
      {"To make an existing mesh follow a surface, cutting takes the hexes inside the surface (here the 8 middle "
       "hexes of a 4 x 4 x 4 grid, whose centres are inside a sphere of radius 1.2), pillows them, and dices the new "
       "sheet into two. The 24 quads around the block get two new hexes each: 64 + 48 = 112 hexes and 12 + 2 = 14 "
       "sheets.",
       "Between the two new sheets lies a layer of quads shared by their hexes; its vertices are moved onto the "
       "sphere, so that layer is a quad mesh of the sphere inside the volume. With one sheet instead of two, the "
       "old hexes along the block's edges would have to bend around the surface.",
       "Both new sheets are closed, parallel to each other, and each meets the 6 grid sheets through the block in "
       "one loop: 48 + 12 = 60 chords."},
      "The two nested closed surfaces of mid-quads: the two new sheets, with the captured sphere between them. "
      "Together they are one base-complex sheet (highlighted), whose 6 blocks hold the new hexes.",
      "Set clip x at 0.5 to cut the mesh in half: the two sheets are two nested rings around the middle block.",
      "[SJ08] §3.2.2.1"};
  s.highlight = [](const Analysis& an) { return inserted(an, 64); };
  return s;
}

Stop graft_stop() {
  Stop s;
  s.name = "graft";
  const HexMesh grid = make_grid(3, 3, 2);
  s.mesh = graft(grid, hexes_under_boundary_box(grid, {1, 1, 1.9, 2, 2, 2.1}));
  s.text = {
      "Grafting: a sheet that meets the boundary in a loop",
      "Grafting pillows the hexes under a patch of the boundary without that patch: the new sheet meets the "
      "boundary in one loop around it.",
      {"Grafting prepares a mesh for a branch to be attached to a patch of its boundary: the patch's outline must "
       "be followed by one chord. Here the patch is the middle quad of the top of a 3 x 3 x 2 grid; the hex under it "
       "is pillowed, but not across the patch itself, so the pillow has 5 quads (4 sides and the bottom): 18 + 5 = "
       "23 hexes, 8 + 1 = 9 sheets.",
       "The new sheet is a cup under the patch. Where its rim reaches the top it draws one loop on the boundary, "
       "around the patch: that loop is a chord of the new sheet and a top sheet, and a branch mesh glued inside the "
       "loop would continue the sheets through it."},
      "The cup of mid-quads under the top face (z = 2, the one facing you): the new sheet, open at the top, its rim a "
      "loop around the middle "
      "quad; the highlighted base-complex sheet is the same cup, one block per new hex.",
      "Untick \"boundary\" and turn the view a little: the cup's rim is the loop drawn on the face z = 2.",
      "[SJ08] §3.2.2.2"};
  s.highlight = [](const Analysis& an) { return inserted(an, 18); };
  return s;
}

Stop polycube_stop() {
  Stop s;
  s.name = "polycube";
  // A corner voxel with one arm along each axis, each voxel split 2 x 2 x 2.
  s.mesh = make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 2);
  s.text = {
      "The base complex, its sheets and the main sheets",
      "On a polycube the singular edges cut the mesh into blocks; sheets of blocks, their matrix and the few main "
      "sheets that cover everything.",
      {"This polycube has a corner voxel and one arm along each axis, each voxel split into 8 hexes (32 in all). Its "
       "singular edges are the edges of the boundary where the surface turns (valence 1 outward, 3 inward); with the "
       "surfaces they span they cut the mesh into 4 blocks, one per voxel: the base complex.",
       "A base-complex sheet is a layer of blocks across one direction ([Xu18]): the corner voxel's x layer also "
       "runs through the y and z arms, while the x arm's own x layer is alone. So there are 6 sheets, 2 per "
       "direction, and the matrix view shows how each pair meets (adjacent, intersecting or both).",
       "The main sheets are a smallest set of sheets covering every block, chosen by their scores: they are the "
       "coarse skeleton [Xu18] shows first."},
      "The two highlighted main sheets: a sheet of 3 blocks and the arm it misses; together their blocks, lit in "
      "orange, are all 4.",
      "Press ▶ in the Main sheets panel, one main sheet at a time, until all 4 components are covered; then click a "
      "green disk of the matrix.",
      "[Xu18] §4.2, §4.3, §5"};
  s.highlight = [](const Analysis& an) { return Highlight{raw_ids(an.sheets().main().main), "", {}}; };
  return s;
}

}  // namespace hexproof::tour
