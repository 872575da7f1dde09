// Every tour stop's mesh against counts worked out by hand (in the comments), its highlight,
// and the page data the tour writes (tour/tour_page.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "reference/analysis/analysis.h"
#include "tour/tour_page.h"
#include "tour/tour_stop.h"

using namespace hexproof::validators;

namespace hexproof::tour {
namespace {

struct Expected {
  std::size_t hexes, fine_sheets, chords, components, bc_sheets;
  std::vector<std::string> failed;  // failed checks, in report order
  std::size_t highlighted_sheets;
  std::size_t highlighted_components;   // components of the highlighted sheets together
  std::string check;                    // the highlighted check
  std::vector<std::size_t> fine_quads;  // per highlighted fine sheet, its hex crossings
  bool structure = true;                // the counts above the failed checks are checked
};

std::vector<std::string> failed_checks(const Analysis& an) {
  std::vector<std::string> out;
  for (const CheckResult& c : an.validation().checks) {
    if (c.failed()) out.push_back(c.name);
  }
  return out;
}

void expect_stop(const std::string& name, const Expected& e) {
  SCOPED_TRACE(name);
  Stop stop = make_stop(name);
  EXPECT_EQ(stop.name, name);
  EXPECT_FALSE(stop.text.title.empty());
  EXPECT_FALSE(stop.text.explain.empty());
  EXPECT_EQ(stop.text.cite.rfind("[", 0), 0u) << stop.text.cite;
  const Analysis an = analyze(stop.mesh);
  EXPECT_EQ(an.mesh().hex_count(), e.hexes);
  EXPECT_EQ(failed_checks(an), e.failed);
  const Highlight h = stop.highlight(an);
  EXPECT_EQ(h.check, e.check);
  if (!e.check.empty()) {
    EXPECT_NE(stop.text.look.find(e.check) + stop.text.explain[0].find(e.check), 2 * std::string::npos)
        << "the text names the check";
  }
  if (!e.structure) return;
  ASSERT_TRUE(an.analysed());
  std::vector<std::size_t> quads;
  const nlohmann::json surfaces = fine_sheet_surfaces(an, h.fine_sheets);
  for (const auto& f : surfaces) quads.push_back(f["quads"].size() / 12);
  EXPECT_EQ(quads, e.fine_quads);
  EXPECT_EQ(an.fine_dual().sheet_count(), e.fine_sheets);
  EXPECT_EQ(an.fine_dual().chord_count(), e.chords);
  EXPECT_EQ(an.base_complex().component_count(), e.components);
  EXPECT_EQ(an.sheets().sheets().sheet_count(), e.bc_sheets);
  EXPECT_EQ(h.sheets.size(), e.highlighted_sheets);
  std::set<std::uint32_t> lit;
  for (std::uint32_t s : h.sheets) {
    for (std::uint32_t c : an.sheets().sheets().components(SheetId(s)).raw()) lit.insert(c);
  }
  EXPECT_EQ(lit.size(), e.highlighted_components);
}

// 3 x 3 x 3 grid: 3 layers per direction (9 sheets), 9 columns per direction (27 chords), no
// interior singularity (1 component) with its 3 sheets, all highlighted.
// Highlighted fine sheets: the three through the middle hex, 9 hexes each.
TEST(TourStops, Grid) { expect_stop("grid", {27, 9, 27, 1, 3, {}, 3, 1, "", {9, 9, 9}}); }

// Padded 2 x 2 x 2 grid: 8 + 24 hexes; the 6 grid sheets and the pillow sheet (7); the grid's
// 12 chords plus one loop where the pillow sheet meets each grid sheet (18); the inner block and
// a slab per side (7 components); the three axis sheets and the pillow sheet (4 base-complex
// sheets). Highlighted: the pillow sheet, on the 6 slabs, and as a fine sheet through the 24
// padding hexes.
TEST(TourStops, Pillow) { expect_stop("pillow", {32, 7, 18, 7, 4, {}, 1, 6, "", {24}}); }

// The padded cube with one x sheet diced in 3: that sheet crossed 4 grid and 8 padding hexes,
// 12 -> 36 (56 hexes), 7 + 2 sheets; each copy carries the sheet's 5 chords (2 y, 2 z sheets
// and the pillow), 18 + 10 = 28. The base complex is the padded cube's: 7 and 4. Highlighted:
// the x base-complex sheet (the inner block and the 4 slabs around x), and the 3 copies of 12.
TEST(TourStops, Dice) { expect_stop("dice", {56, 9, 28, 7, 4, {}, 1, 5, "", {12, 12, 12}}); }

// One of the three copies extracted again: 56 - 12 = 44 hexes, 8 sheets, 28 - 5 = 23 chords,
// the same base complex.
TEST(TourStops, Extract) { expect_stop("extract", {44, 8, 23, 7, 4, {}, 1, 5, "", {12, 12}}); }

// Revolved 2 x 2 square, 8 steps, a quarter turn: 32 hexes; 8 sheets across the ring and the
// four long layers glued into 1 (9); chords: 4 per step across (32) and the 4 long columns
// glued into 1 (33). No singular vertex: 1 component, whose only base-complex sheet is the one
// across the ring (the long directions have no links), so no base-complex sheet is highlighted;
// the fine sheet crosses each of the 32 hexes twice (64 quads).
TEST(TourStops, QuarterTurn) { expect_stop("quarter-turn", {32, 9, 33, 1, 1, {}, 0, 0, "", {64}}); }

// Revolved 1 x 1 square, 8 steps, a half turn: 8 hexes; 8 sheets across and the radial and the
// vertical layer, each glued to itself flipped (10, two Moebius bands of 8 quads); chords: 2 per
// step (16) and the one long column (17).
TEST(TourStops, HalfTurn) { expect_stop("half-turn", {8, 10, 17, 1, 1, {}, 0, 0, "", {8, 8}}); }

// The chevron: A and B share A's faces x+ and y+ (hex_doublet); A's and B's bottom quads share
// edges 1-2 and 2-3 and their top quads 5-6 and 6-7 (boundary_face_doublet); B's corner at
// vertex 2 has its edges along -y, -x, +z: a negative frame (inverted_hex); the edge between
// the two shared faces is interior in these two hexes only (interior_edge_of_valence_2).
TEST(TourStops, HexDoublet) {
  expect_stop(
      "hex-doublet",
      {2, 0, 0, 0, 0, {"hex_doublet", "boundary_face_doublet", "interior_edge_of_valence_2", "inverted_hex"}, 0, 0,
       "hex_doublet", {}, false});
}
// A square prism cut along its diagonal: the middle vertical edge lies in the two hexes only
// (valence 2: interior_edge_of_valence_2, the stop's check), so they share both halves of the
// diagonal face (hex_doublet); their top and bottom quads share two edges
// (boundary_face_doublet); each is flat at that edge (degenerate_hex).
TEST(TourStops, Valence2Edge) {
  expect_stop("valence-2-edge", {2,
                                 0,
                                 0,
                                 0,
                                 0,
                                 {"hex_doublet", "boundary_face_doublet", "interior_edge_of_valence_2", "degenerate_hex"},
                                 0,
                                 0,
                                 "interior_edge_of_valence_2",
                                 {},
                                 false});
  // The edge through (1, 1) is interior with exactly two hexes around it.
  const Analysis an = analyze(make_stop("valence-2-edge").mesh);
  std::size_t valence2 = 0;
  for (std::uint32_t e = 0; e < an.topology().edge_count(); ++e) {
    const EdgeId id(e);
    if (!an.topology().edge_on_boundary(id) && an.topology().edge_fan(id).size() == 2) ++valence2;
  }
  EXPECT_EQ(valence2, 1u);
}

// Four hexes around a vertex of a flat top, two of them with a top quad: those two quads share
// the two top edges at the vertex (boundary_face_doublet) and turn 180 degrees there, flattening
// their two hexes (degenerate_hex); no two hexes share two faces, so hex_doublet passes.
TEST(TourStops, FaceDoublet) {
  expect_stop("face-doublet",
              {4, 0, 0, 0, 0, {"boundary_face_doublet", "degenerate_hex"}, 0, 0, "boundary_face_doublet", {}, false});
}

// Cubes sharing one corner: its link is two triangles (not a disk), its boundary faces two
// cycles, its boundary star two disks.
TEST(TourStops, VertexLink) {
  expect_stop("vertex-link", {2,
                              0,
                              0,
                              0,
                              0,
                              {"vertex_link_not_sphere_or_disk", "boundary_vertex_not_one_cycle",
                               "mitchell_4_boundary_star_is_one_disk"},
                              0,
                              0,
                              "vertex_link_not_sphere_or_disk",
                              {},
                              false});
}

// Cubes sharing one edge: both its ends have two-triangle links, the edge is in 4 boundary quads,
// the stars of its ends are two disks, and its hexes form two fans.
TEST(TourStops, TouchingEdge) {
  expect_stop("touching-edge", {2,
                                0,
                                0,
                                0,
                                0,
                                {"vertex_link_not_sphere_or_disk", "boundary_edge_not_in_two_faces",
                                 "mitchell_4_boundary_star_is_one_disk", "mitchell_7_vertex_pair_has_one_edge_fan"},
                                0,
                                0,
                                "boundary_edge_not_in_two_faces",
                                {},
                                false});
}

TEST(TourStops, ExtractTextGivesTheRefusal) {
  const Stop s = make_stop("extract");
  std::string all;
  for (const std::string& p : s.text.explain) all += p;
  EXPECT_EQ(all.find("\"\""), std::string::npos) << "the refused extraction has a reason";
}

// 3 x 3 x 3 grid with its corner hex (2..3)^3 pillowed on all 6 faces: 33 hexes, 9 + 1 sheets, 27 chords
// and the pillow's 3 with the layers through that hex (30). The pillow's outer edges at (2,2,2)
// (valence 5) cut the rest along the planes 2 into 7 blocks, plus the shrunk hex and the 6
// pillow hexes: 14 components; 2 layers per direction and the pillow: 7 base-complex sheets.
// The 3 faces at the corner are captured by their layer and the pillow: highlighted, the 3
// layers (9 hexes and 4 pillow hexes each: 13) and the pillow sheet (6).
TEST(TourStops, SurfaceCapture) {
  expect_stop("surface-capture", {33, 10, 30, 14, 7, {}, 0, 0, "", {13, 13, 13, 6}});
  const Analysis an = analyze(make_stop("surface-capture").mesh);
  std::size_t several = 0;
  for (const SurfaceCapture& c : an.constraints().surfaces) several += c.sheets.size() > 1 ? 1 : 0;
  EXPECT_EQ(an.constraints().surfaces.size(), 6u);
  EXPECT_EQ(several, 3u);
}

// 4 x 2 x 2 grid with hex (1, 1, 1), at the top back edge y = z = 2, pillowed: 16 + 6 hexes;
// 4 + 2 + 2 layers and the pillow (9 sheets); 4 + 8 + 8 columns and the pillow's loop with each
// of the three layers through that hex (23 chords). The planes x = 1, x = 2, y = 1, z = 1 hold
// singular edges of the pillow and cut the rest into 3 x 2 x 2 - 1 = 11 blocks, plus the shrunk
// hex and its 6 pillow hexes: 18 components; 3 + 2 + 2 block layers and the pillow's: 8 sheets.
// The box edge's second mesh edge has both sides on pillow hexes: one uncaptured edge, the
// column's chord (hexes 12, the -x pillow hex, the shrunk hex, the +x pillow hex, 14, 15: 6
// visits) in two runs; the other 11 curves satisfied. Highlighted: that curve.
TEST(TourStops, CurveCapture) {
  expect_stop("curve-capture", {22, 9, 23, 18, 8, {}, 0, 0, "", {}});
  const Stop stop = make_stop("curve-capture");
  const Analysis an = analyze(stop.mesh);
  const Highlight h = stop.highlight(an);
  ASSERT_EQ(h.feature_kind, "curve");
  const auto& curves = an.constraints().curves;
  ASSERT_EQ(curves.size(), 12u);
  EXPECT_EQ(an.constraints().curves_satisfied(), 11u);
  const CurveCapture& c = curves[h.feature_index];
  EXPECT_EQ(an.constraints().features.curves.edges[h.feature_index].size(), 4u);
  EXPECT_EQ(c.uncaptured_edges, 1u);
  EXPECT_FALSE(c.consecutive);
  ASSERT_EQ(c.chords.size(), 1u);
  EXPECT_EQ(an.fine_dual().chord(c.chords[0]).length, 6u);
}

// The 4 x 4 x 1 grid pressed into a cylinder: still a grid (16 hexes, 4 + 4 + 1 sheets, 4 + 4 +
// 16 chords, 1 component, 3 base-complex sheets), with 3 feature surfaces (top, bottom, the wall)
// and 2 closed feature curves (the rims, 16 edges each). A top-rim edge on the side x = 4 has
// its top quad in the one horizontal layer and its wall quad in the layer x in [3, 4]: its chord
// is the row along y in that layer, 4 hexes long; round the rim the four sides give four such
// rows, each over one run of 4 edges. Both rims share the same four chords (the horizontal layer
// captures top and bottom).
TEST(TourStops, CurveChords) {
  expect_stop("curve-chords", {16, 9, 24, 1, 3, {}, 0, 0, "", {}});
  const Stop stop = make_stop("curve-chords");
  const Analysis an = analyze(stop.mesh);
  const Highlight h = stop.highlight(an);
  ASSERT_EQ(h.feature_kind, "curve");
  const ConstraintReport& r = an.constraints();
  ASSERT_EQ(r.features.curves.edges.size(), 2u);
  EXPECT_EQ(r.surfaces.size(), 3u);
  EXPECT_EQ(r.curves_satisfied(), 2u);
  EXPECT_EQ(r.features.curves.edges[h.feature_index].size(), 16u);
  EXPECT_TRUE(r.features.curves.chains[h.feature_index].closed);
  const CurveCapture& c = r.curves[h.feature_index];
  EXPECT_EQ(c.uncaptured_edges, 0u);
  EXPECT_TRUE(c.consecutive);
  ASSERT_EQ(c.chords.size(), 4u);
  for (std::uint32_t k : c.chords) EXPECT_EQ(an.fine_dual().chord(k).length, 4u);
  EXPECT_EQ(r.curves[1 - h.feature_index].chords.size(), 4u);
}

// The 3 x 2 x 1 grid with x stretched by 1 + y / 2: 6 hexes, 3 + 2 + 1 sheets, 2 + 3 + 6 chords,
// no interior singularity (1 component, 3 base-complex sheets). The row y in [0, 1] has x edges
// 1 and 1.5 on its two sides (keystone 2/3, 3 hexes); the outer column's y edges run (1, 1) and
// (1.5, 1), so its hexes' y axis is (5, 4) against the x axis: 38.66 degrees (2 hexes).
TEST(TourStops, Keystone) {
  expect_stop("keystone", {6, 6, 11, 1, 3, {}, 0, 0, "", {3, 2}});
  const Stop stop = make_stop("keystone");
  const Analysis an = analyze(stop.mesh);
  const Highlight h = stop.highlight(an);
  ASSERT_EQ(h.fine_sheets.size(), 2u);
  const auto& q = an.constraints().sheets;
  const SheetQuality& row = q[h.fine_sheets[0]];
  const SheetQuality& column = q[h.fine_sheets[1]];
  EXPECT_NEAR(row.keystone.min, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(row.keystone.max, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(column.orthogonality.min, std::atan2(4.0, 5.0) * 180.0 / std::acos(-1.0), 1e-9);
  EXPECT_NEAR(column.orthogonality.max, column.orthogonality.min, 1e-9);
}

// 4 x 4 x 4 grid cut by a sphere around its 8 middle hexes: 24 interface quads, two new hexes
// each (112); 12 + 2 sheets; 48 grid chords and a loop of each new sheet with each of the 6 grid
// sheets through the block (60). Singular: the block's edges inside (valence 3) and outside
// (valence 5), whose surfaces cut the outside along the grid planes 1 and 3 into 26 blocks, plus
// the inner block and 6 slabs of the two new layers (the edges between the layers have
// valence 4): 33 components. Sheets per direction: two outer layers of 9 blocks and the middle
// one of 8 + 4 slabs + the inner block (13), and the new layers' sheet on the 6 slabs: 10.
TEST(TourStops, Cut) { expect_stop("cut", {112, 14, 60, 33, 10, {}, 1, 6, "", {24, 24}}); }

// 3 x 3 x 2 grid grafted under its top middle quad: the hex under it pillowed on its 5 other
// quads (23 hexes), 8 + 1 sheets, 21 chords and the cup's 3 (with the middle x and y sheets and
// the top z sheet): 24. The cup's edges (valence 3 inside, 5 outside) cut every hex apart: 23
// components; 3 + 3 + 2 layers and the cup: 9 base-complex sheets, the cup's on its 5 blocks.
TEST(TourStops, Graft) { expect_stop("graft", {23, 9, 24, 23, 9, {}, 1, 5, "", {5}}); }

// Corner voxel and three arms, split 2 x 2 x 2: 32 hexes; per direction 2 layers through the
// corner and the two other arms and 2 in the arm along it (12 sheets); 4 columns each through the
// corner and its arm and through the two other arms (36 chords); one block per voxel (4); per
// direction the corner's sheet (3 blocks) and the arm's (1): 6. Main sheets: a sheet of 3 blocks
// and the arm it misses, 2 sheets on 4 blocks.
TEST(TourStops, Polycube) { expect_stop("polycube", {32, 12, 36, 4, 6, {}, 2, 4, "", {}}); }

TEST(TourStops, EveryNameBuildsAndUnknownNamesAreRefused) {
  const auto& names = stop_names();
  EXPECT_EQ(names.size(), 18u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_THROW((void)make_stop("no-such-stop"), std::invalid_argument);
}

TEST(TourPage, StopJsonLinksNeighbours) {
  const auto& names = stop_names();
  const Stop s = make_stop(names[0]);
  const nlohmann::json first = stop_json(s, {{1, 2}, "", {}}, names, 0);
  EXPECT_TRUE(first["prev"].is_null());
  EXPECT_EQ(first["next"], names[1] + ".html");
  EXPECT_EQ(first["index"], "index.html");
  EXPECT_EQ(first["highlight"]["sheets"], nlohmann::json::array({1, 2}));
  const nlohmann::json last = stop_json(s, {}, names, names.size() - 1);
  EXPECT_TRUE(last["next"].is_null());
  EXPECT_EQ(last["prev"], names[names.size() - 2] + ".html");
}

TEST(TourPage, IndexListsEveryEntryEscaped) {
  const std::string html = index_html(
      {{"a", "A <b>", "one & two", "[SJ08] §2.1", "<svg></svg>"}, {"b", "B", "three", "[Xu18] §3", "<svg></svg>"}});
  EXPECT_NE(html.find("href=\"a.html\""), std::string::npos);
  EXPECT_NE(html.find("href=\"b.html\""), std::string::npos);
  EXPECT_NE(html.find("A &lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("one &amp; two"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(TourPage, ThumbnailHasOneQuadPerBoundaryFace) {
  const Stop s = make_stop("grid");
  const Analysis an = analyze(s.mesh);
  std::vector<std::uint8_t> lit(an.mesh().hex_count(), 0);
  lit[0] = 1;  // the corner hex: its 3 boundary quads lit
  const std::string svg = thumbnail_svg(an.mesh(), an.topology(), lit);
  std::size_t paths = 0, lit_paths = 0;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  for (std::size_t at = svg.find("#f4a259"); at != std::string::npos; at = svg.find("#f4a259", at + 1)) ++lit_paths;
  EXPECT_EQ(paths, 54u);  // 6 sides x 9 quads
  EXPECT_EQ(lit_paths, 3u);
}

}  // namespace
}  // namespace hexproof::tour
