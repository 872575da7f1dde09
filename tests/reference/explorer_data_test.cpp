#include "reference/export/explorer_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string_view>

#include "generators/grid.h"
#include "generators/tets_to_hexes.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/export/explorer_chord_nodes.h"
#include "reference/export/explorer_hex_complex.h"
#include "reference/export/explorer_page.h"
#include "reference/io/base64.h"
#include "reference/io/gzip.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/reference_cell.h"
#include "reference/report/sheets_report.h"
#include "support/analysis.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Every stage of analyze on one mesh, as the explore command wires them.
struct Stages {
  testing::Analysis a;
  FineDual dual;
  std::unique_ptr<SheetDecomposition> sheets;
  DualSurfaceAnalyses duals;
  ConstraintReport constraints;
};

std::unique_ptr<Stages> stages(HexMesh m) {
  auto s = std::make_unique<Stages>(Stages{testing::analyse(std::move(m)), {}, nullptr, {}, {}});
  s->dual = FineDual::build(s->a.topo);
  s->sheets = std::make_unique<SheetDecomposition>(s->a.bc, MetricProfile::kPaper);
  s->duals = analyse_dual_surfaces(s->a.mesh, s->a.topo, s->a.bc, *s->sheets);
  s->constraints = measure_constraints(s->a.mesh, s->a.topo, s->dual);
  return s;
}

// A validation report with one failed check naming the given hexes.
nlohmann::json validation_with_hexes(const std::vector<std::uint64_t>& hexes) {
  return {{"valid", hexes.empty()},
          {"checks",
           {{{"name", "inverted_hex"}, {"element", "hex"}, {"count", hexes.size()}, {"examples", hexes},
             {"passed", hexes.empty()}, {"severity", "error"}}}}};
}

ExplorerInputs inputs(const Stages& s, nlohmann::json validation) {
  return {.title = "t.mesh", .summary = "line one\nline two\n", .reason = "", .validation_json = std::move(validation),
          .mesh = &s.a.mesh, .topo = &s.a.topo, .sing = &s.a.sing, .bc = &s.a.bc, .dual = &s.dual,
          .sheets = s.sheets.get(), .duals = &s.duals, .constraints = &s.constraints};
}

// How far a decoded point may be from the mesh's: half a quantization step, plus float rounding.
double point_tolerance(const ExplorerData& d) { return d.meta.at("frame").at("step").get<double>() * 0.5 + 1e-6; }

std::vector<std::uint32_t> ints(const ExplorerData& d, const std::string& name) {
  const std::vector<double> v = explorer_array(d, name);
  return {v.begin(), v.end()};
}

TEST(ExplorerData, BoundaryQuadsDecodeToTheMeshBoundary) {
  const auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  const Topology& topo = s->a.topo;
  const std::vector<double> points = explorer_array(d, "points");
  const auto quads = ints(d, "boundary_quads"), comp = ints(d, "boundary_face_component");
  ASSERT_EQ(quads.size(), 4 * topo.boundary_face_count());
  std::size_t q = 0;
  for (FaceId f : topo.faces()) {
    if (!topo.face_on_boundary(f)) continue;
    const auto vs = topo.face_vertices(f);
    for (int k = 0; k < 4; ++k) {
      const Point3 p = s->a.mesh.point(vs[k]);
      const std::uint32_t v = quads[4 * q + k];
      EXPECT_NEAR(points[3 * v], p.x, point_tolerance(d));
      EXPECT_NEAR(points[3 * v + 1], p.y, point_tolerance(d));
      EXPECT_NEAR(points[3 * v + 2], p.z, point_tolerance(d));
    }
    const HexId h = topo.face_halffaces(f)[0].hex();
    EXPECT_EQ(comp[q], s->a.bc.component_of_hex(h).value);
    ++q;
  }
}

TEST(ExplorerData, StructureArraysMatchTheReportCounts) {
  const auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  const nlohmann::json r = explorer_meta(d).at("report");
  const auto curve_offsets = ints(d, "curve_offsets"), valence = ints(d, "curve_valence");
  ASSERT_EQ(curve_offsets.size(), r.at("singularities").at("curve_count").get<std::size_t>() + 1);
  EXPECT_EQ(curve_offsets.back(), r.at("singularities").at("edges").get<std::uint32_t>());
  // Each curve as its vertex chain (curve c's starts at curve_offsets[c] + c): consecutive
  // entries are the ends of its edges, in walking order.
  const auto curve_chain = ints(d, "curve_vertices");
  ASSERT_EQ(curve_chain.size(), curve_offsets.back() + s->a.sing.curve_count());
  const std::vector<double> curve_points = explorer_array(d, "points");
  const auto same_point = [&](std::uint32_t id, VertexId v) {
    const Point3 p = s->a.mesh.point(v);
    return std::abs(curve_points[3 * id] - p.x) <= point_tolerance(d) &&
           std::abs(curve_points[3 * id + 1] - p.y) <= point_tolerance(d) &&
           std::abs(curve_points[3 * id + 2] - p.z) <= point_tolerance(d);
  };
  for (CurveId c : s->a.sing.curves()) {
    const auto edges = s->a.sing.curve_edges(c);
    ASSERT_EQ(curve_offsets[c.value + 1] - curve_offsets[c.value], edges.size());
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const auto ends = s->a.topo.edge_vertices(edges[k]);
      const std::uint32_t a = curve_chain[curve_offsets[c.value] + c.value + k], b = curve_chain[curve_offsets[c.value] + c.value + k + 1];
      EXPECT_TRUE((same_point(a, ends[0]) && same_point(b, ends[1])) || (same_point(a, ends[1]) && same_point(b, ends[0])))
          << "curve " << c.value << " edge " << k;
    }
  }
  for (CurveId c : s->a.sing.curves()) EXPECT_EQ(valence[c.value], s->a.sing.curve(c).valence);
  EXPECT_EQ(explorer_array(d, "singular_vertices").size(), r.at("singularities").at("vertices").get<std::size_t>());
  const auto link_offsets = ints(d, "link_offsets");
  ASSERT_EQ(link_offsets.size(), r.at("base_complex").at("links").get<std::size_t>() + 1);
  EXPECT_EQ(link_offsets.back(), r.at("base_complex").at("complex_edges").get<std::uint32_t>());
  EXPECT_EQ(explorer_array(d, "corners").size(), r.at("base_complex").at("corners").get<std::size_t>());
  // The page anchors the exploded view at each component's links (derived below): no centroids.
  EXPECT_FALSE(d.meta.at("arrays").contains("component_centroids"));
  EXPECT_EQ(d.meta.at("summary"), nlohmann::json({"line one", "line two"}));
  // Each link as its vertex chain in walking order from its front to its back (the page's
  // link edges and link ends): link l's chain starts at link_offsets[l] + l.
  const auto closed = ints(d, "link_closed"), chain = ints(d, "link_vertices");
  ASSERT_EQ(closed.size(), s->a.bc.link_count());
  ASSERT_EQ(chain.size(), link_offsets.back() + s->a.bc.link_count());
  const std::vector<double> points = explorer_array(d, "points");
  const auto near = [&](std::uint32_t id, const Point3& p) {
    EXPECT_NEAR(points[3 * id], p.x, point_tolerance(d));
    EXPECT_NEAR(points[3 * id + 1], p.y, point_tolerance(d));
    EXPECT_NEAR(points[3 * id + 2], p.z, point_tolerance(d));
  };
  const auto corners = ints(d, "corners");
  for (LinkId id : s->a.bc.links()) {
    const std::uint32_t l = id.value;
    const Link& k = s->a.bc.link(id);
    EXPECT_EQ(closed[l], k.closed ? 1u : 0u);
    const std::uint32_t first = link_offsets[l] + l, last = link_offsets[l + 1] + l;
    ASSERT_LT(first, last);
    VertexId at = k.front;
    near(chain[first], s->a.mesh.point(at));
    for (std::uint32_t e = 0; e < last - first; ++e) {
      const auto ends = s->a.topo.edge_vertices(s->a.bc.link_edges(id)[e]);
      at = ends[0] == at ? ends[1] : ends[0];
      near(chain[first + e + 1], s->a.mesh.point(at));
    }
    near(chain[last], s->a.mesh.point(k.closed ? k.front : k.back));
    if (!k.closed) {
      for (std::uint32_t e : {chain[first], chain[last]}) EXPECT_NE(std::find(corners.begin(), corners.end(), e), corners.end());
    }
  }
  // Rocket's components are blocks whose every visit has a dual face: the page takes each
  // component's links from the corners of its dual faces, so they are not sent.
  ASSERT_TRUE(d.meta.at("derived").at("component_links_from_dual_faces").get<bool>());
  EXPECT_FALSE(d.meta.at("arrays").contains("component_links"));
  const auto face_offsets = ints(d, "dual_face_offsets"), face_points = ints(d, "dual_face_points"),
             face_comp = ints(d, "dual_face_component"), vertex_link = ints(d, "dual_vertex_link");
  std::vector<std::vector<std::uint32_t>> links_of(s->a.bc.component_count());
  for (std::size_t f = 0; f < face_comp.size(); ++f) {
    for (std::uint32_t i = face_offsets[f]; i < face_offsets[f + 1]; ++i) links_of[face_comp[f]].push_back(vertex_link[face_points[i]]);
  }
  for (std::uint32_t c = 0; c < s->a.bc.component_count(); ++c) {
    auto& got = links_of[c];
    std::sort(got.begin(), got.end());
    got.erase(std::unique(got.begin(), got.end()), got.end());
    const auto want = s->a.bc.component_links(ComponentId(c)).raw();
    EXPECT_EQ(got, std::vector<std::uint32_t>(want.begin(), want.end())) << "component " << c;
  }
}

// The sheets' component and side-patch lists leave the meta JSON for delta-coded arrays.
TEST(ExplorerData, SheetListsDecodeToTheDecomposition) {
  const auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  const auto list = explorer_meta(d).at("report").at("sheets").at("list");
  const auto side_offsets = ints(d, "sheet_side_patch_offsets"), sides = ints(d, "sheet_side_patches"),
             side_counts = ints(d, "sheet_side_patch_counts");
  // The side patches the sheet panel lists (the first 40) and their count.
  const auto listed = d.meta.at("derived").at("sheet_side_patches_listed").get<std::size_t>();
  EXPECT_EQ(listed, 40u);
  // Rocket's sheets' components are those of their dual faces: taken from there, not sent.
  ASSERT_TRUE(d.meta.at("derived").at("sheet_components_from_dual_faces").get<bool>());
  EXPECT_FALSE(d.meta.at("arrays").contains("sheet_components"));
  const auto first_face = ints(d, "sheet_dual_faces"), face_comp = ints(d, "dual_face_component");
  const SheetDecomposition& sd = *s->sheets;
  ASSERT_EQ(list.size(), sd.sheets().sheet_count());
  ASSERT_EQ(first_face.size(), list.size() + 1);
  ASSERT_EQ(side_offsets.size(), list.size() + 1);
  for (std::uint32_t i = 0; i < list.size(); ++i) {
    EXPECT_FALSE(list[i].contains("components"));
    EXPECT_FALSE(list[i].contains("side_patches"));
    const auto want_c = sd.sheets().components(SheetId(i)).raw();
    const auto want_s = sd.side_patches(SheetId(i)).raw();
    std::vector<std::uint32_t> comps(face_comp.begin() + first_face[i], face_comp.begin() + first_face[i + 1]);
    std::sort(comps.begin(), comps.end());
    comps.erase(std::unique(comps.begin(), comps.end()), comps.end());
    EXPECT_EQ(comps, std::vector<std::uint32_t>(want_c.begin(), want_c.end()));
    EXPECT_EQ(side_counts[i], want_s.size());
    EXPECT_EQ(std::vector<std::uint32_t>(sides.begin() + side_offsets[i], sides.begin() + side_offsets[i + 1]),
              std::vector<std::uint32_t>(want_s.begin(), want_s.begin() + std::min(want_s.size(), listed)));
  }
}

// The page's sheet sections are analyze's without each sheet's component list (not written at
// all, rather than written and erased).
TEST(ExplorerData, SheetSectionsWithoutComponentsDropOnlyThem) {
  const auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  nlohmann::json with, without;
  add_sheet_sections(with, *s->sheets, false);
  add_sheet_sections(without, *s->sheets, false, nullptr, false);
  ASSERT_GT(with.at("sheets").at("list").size(), 0u);
  for (auto& sheet : with["sheets"]["list"]) {
    EXPECT_TRUE(sheet.contains("components"));
    sheet.erase("components");
  }
  EXPECT_EQ(with, without);
}

// The relation list travels as arrays (the integer keys) and, unless the page can compute them
// (the paper profile: p from the side-patch counts), JSON columns (m, p): entry i of every one
// is relation i, and the page's m and p are the report's doubles.
void expect_relation_list(const ExplorerData& d, const SheetDecomposition& sheets, bool p_derived) {
  const nlohmann::json relations = explorer_meta(d).at("report").at("relations");
  const nlohmann::json want = relation_list_json(sheets);
  ASSERT_FALSE(relations.contains("list"));
  ASSERT_GT(want.size(), 0u);
  EXPECT_EQ(relations.at("count").get<std::size_t>(), want.size());
  ASSERT_EQ(d.meta.at("derived").at("relation_p_from_side_patches").get<bool>(), p_derived);
  const nlohmann::json& columns = relations.at("columns");
  EXPECT_EQ(columns.empty(), p_derived);
  const nlohmann::json& names = relations.at("kind_names");
  const auto ra = ints(d, "relation_a"), rb = ints(d, "relation_b"), kind = ints(d, "relation_kind"),
             groups = ints(d, "relation_I"), cells = ints(d, "relation_shared_components"),
             sides = ints(d, "relation_shared_side_patches"), side_counts = ints(d, "sheet_side_patch_counts");
  ASSERT_EQ(ra.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    // The page's computation (explorer/src/data.js, relationList).
    const double denom = static_cast<double>(side_counts[ra[i]] + side_counts[rb[i]]);
    const double p = denom > 0 ? sides[i] / denom : 0.0;
    const double m = kind[i] == 0 ? p : kind[i] == 1 ? groups[i] : (p + 1) * groups[i];
    const nlohmann::json entry = {{"I", groups[i]},
                                  {"a", ra[i]},
                                  {"b", rb[i]},
                                  {"kind", names.at(kind[i])},
                                  {"m", p_derived ? nlohmann::json(m) : columns.at("m").at(i)},
                                  {"p", p_derived ? nlohmann::json(p) : columns.at("p").at(i)},
                                  {"shared_components", cells[i]},
                                  {"shared_side_patches", sides[i]}};
    EXPECT_EQ(entry, want[i]) << "relation " << i;
  }
}

TEST(ExplorerData, RelationColumnsDecodeToTheRelationList) {
  const auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  expect_relation_list(explorer_data(inputs(*s, validation_with_hexes({}))), *s->sheets, true);
}

// Under the xu2018-code profile p counts component cells, which the page does not have: the
// columns travel.
TEST(ExplorerData, RelationColumnsTravelUnderTheCodeProfile) {
  auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  s->sheets = std::make_unique<SheetDecomposition>(s->a.bc, MetricProfile::kXu2018Code);
  s->duals = analyse_dual_surfaces(s->a.mesh, s->a.topo, s->a.bc, *s->sheets);
  expect_relation_list(explorer_data(inputs(*s, validation_with_hexes({}))), *s->sheets, false);
}

TEST(ExplorerData, DualSurfacesAndChordsDecodeToTheirSheets) {
  const auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  const nlohmann::json list = explorer_meta(d).at("report").at("dual_surfaces").at("list");
  const auto sheet_faces = ints(d, "sheet_dual_faces"), face_comp = ints(d, "dual_face_component");
  ASSERT_EQ(sheet_faces.size(), d.meta.at("report").at("sheets").at("count").get<std::size_t>() + 1);
  for (std::uint32_t sh = 0; sh + 1 < sheet_faces.size(); ++sh) {
    EXPECT_EQ(sheet_faces[sh + 1] - sheet_faces[sh], list[sh].at("faces").get<std::uint32_t>());
    const auto& comps = s->sheets->sheet_components()[sh];
    for (std::uint32_t f = sheet_faces[sh]; f < sheet_faces[sh + 1]; ++f) {
      EXPECT_TRUE(std::find(comps.begin(), comps.end(), face_comp[f]) != comps.end());
    }
  }
  // Dual-surface vertices go as their links; the page places them as link_point does (an open
  // link's arc-length midpoint, a closed link's listed vertex): redone here from the arrays.
  const auto vertex_link = ints(d, "dual_vertex_link"), closed_points = ints(d, "dual_closed_points");
  const auto link_offsets = ints(d, "link_offsets"), chain = ints(d, "link_vertices"), closed = ints(d, "link_closed");
  const std::vector<double> points = explorer_array(d, "points");
  const auto at = [&](std::uint32_t id) { return Point3{points[3 * id], points[3 * id + 1], points[3 * id + 2]}; };
  const auto dist = [](const Point3& a, const Point3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); };
  std::size_t k = 0, next_closed = 0;
  for (const auto& analysis : s->duals) {
    const DualSurface& dual = analysis->dual();
    const auto p = dual.surface.points();
    for (std::uint32_t v = 0; v < dual.vertex_link.size(); ++v, ++k) {
      ASSERT_EQ(vertex_link[k], dual.vertex_link[v].value);
      const std::uint32_t l = vertex_link[k], first = link_offsets[l] + l, last = link_offsets[l + 1] + l;
      Point3 got = at(chain[first]);
      if (closed[l] != 0) {
        got = at(closed_points[next_closed++]);
      } else {
        double total = 0, run = 0;
        for (std::uint32_t i = first; i < last; ++i) total += dist(at(chain[i]), at(chain[i + 1]));
        for (std::uint32_t i = first; i < last; ++i) {
          const Point3 a = at(chain[i]), b = at(chain[i + 1]);
          const double len = dist(a, b);
          if (run + len >= total / 2) {
            const double t = len > 0 ? (total / 2 - run) / len : 0;
            got = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
            break;
          }
          run += len;
        }
      }
      EXPECT_NEAR(got.x, p[3 * v], 4 * point_tolerance(d));
      EXPECT_NEAR(got.y, p[3 * v + 1], 4 * point_tolerance(d));
      EXPECT_NEAR(got.z, p[3 * v + 2], 4 * point_tolerance(d));
    }
  }
  EXPECT_EQ(k, vertex_link.size());
  EXPECT_EQ(next_closed, closed_points.size());
  // Each chord polyline point goes as its node's code (explorer_chord_nodes.h), decoded to the
  // dual-surface vertices of the node: the arc-length midpoint of a 2D link's chain (one
  // polygon side's ends for most) or the mean of a hub's list gives back the skeleton's point.
  std::vector<double> surface_points;  // every dual surface's points, sheet after sheet
  for (const auto& analysis : s->duals) {
    const auto p = analysis->dual().surface.points();
    surface_points.insert(surface_points.end(), p.begin(), p.end());
  }
  const auto vertex = [&](std::uint32_t v) { return Point3{surface_points[3 * v], surface_points[3 * v + 1], surface_points[3 * v + 2]}; };
  const ChordNodeLists nodes = explorer_chord_nodes(d);
  const auto& point_offsets = nodes.offsets;
  const auto& point_vertices = nodes.vertices;
  const auto& point_hub = nodes.hub;
  const auto line_offsets = ints(d, "chord_line_offsets");
  std::size_t point = 0;
  for (const auto& analysis : s->duals) {
    const ChordSkeletons& sk = analysis->skeletons();
    for (std::uint32_t line = 0; line < sk.line_chord.size(); ++line) {
      std::vector<std::uint32_t> ids(sk.lines[line].begin(), sk.lines[line].end());
      if (sk.line_closed[line] != 0) ids.push_back(ids.front());
      for (std::uint32_t id : ids) {
        const std::uint32_t first = point_offsets[point], last = point_offsets[point + 1];
        ASSERT_LT(first, last);
        Point3 got = vertex(point_vertices[first]);
        if (point_hub[point] != 0) {
          got = {};
          for (std::uint32_t i = first; i < last; ++i) {
            const Point3 q = vertex(point_vertices[i]);
            got = {got.x + q.x / (last - first), got.y + q.y / (last - first), got.z + q.z / (last - first)};
          }
        } else {
          double total = 0, run = 0;
          for (std::uint32_t i = first; i + 1 < last; ++i) total += dist(vertex(point_vertices[i]), vertex(point_vertices[i + 1]));
          for (std::uint32_t i = first; i + 1 < last; ++i) {
            const Point3 a = vertex(point_vertices[i]), b = vertex(point_vertices[i + 1]);
            const double len = dist(a, b);
            if (run + len >= total / 2 && len > 0) {
              const double t = (total / 2 - run) / len;
              got = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
              break;
            }
            run += len;
          }
        }
        EXPECT_NEAR(got.x, sk.points[3 * id], 1e-9);
        EXPECT_NEAR(got.y, sk.points[3 * id + 1], 1e-9);
        EXPECT_NEAR(got.z, sk.points[3 * id + 2], 1e-9);
        ++point;
      }
    }
  }
  EXPECT_EQ(point, point_hub.size());
  EXPECT_EQ(line_offsets.back(), point_hub.size());
  const auto line_sheet = ints(d, "chord_line_sheet"), line_chord = ints(d, "chord_line_chord"),
             line_main = ints(d, "chord_line_main");
  ASSERT_FALSE(line_sheet.empty());
  for (std::size_t l = 0; l < line_sheet.size(); ++l) {
    const auto& chords = list[line_sheet[l]].at("chords");
    EXPECT_LT(line_chord[l], chords.at("count").get<std::uint32_t>());
    const auto main = chords.at("main_chords").get<std::vector<std::uint32_t>>();
    EXPECT_EQ(line_main[l] == 1, std::find(main.begin(), main.end(), line_chord[l]) != main.end());
  }
}

// A 2 x 3 x 4 box (worked by hand): 6 feature surfaces of 12, 12, 8, 8, 6, 6 faces (x, y, z
// sides), each captured by the one outer layer of hexes under it; 12 feature curves (the box
// edges), each followed by the one corner column along it (2, 3 or 4 hexes, 4 of each); 8 corners,
// each the corner of one hex.
TEST(ExplorerData, ConstraintArraysMatchTheConstraintsSection) {
  const auto s = stages(make_grid(2, 3, 4));
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  const nlohmann::json c = explorer_meta(d).at("report").at("constraints");
  ASSERT_EQ(c.at("surface_list").size(), 6u);
  ASSERT_EQ(c.at("curve_list").size(), 12u);
  ASSERT_EQ(c.at("vertex_list").size(), 8u);
  const auto face_surface = ints(d, "feature_face_surface"), face_sheet = ints(d, "feature_face_sheet");
  ASSERT_EQ(face_surface.size(), 52u);  // 2 (6 + 8 + 12) boundary faces
  std::vector<std::uint32_t> faces(6, 0);
  for (std::size_t q = 0; q < face_surface.size(); ++q) {
    ASSERT_LT(face_surface[q], 6u);
    ++faces[face_surface[q]];
    const auto sheets = c.at("surface_list")[face_surface[q]].at("sheets").get<std::vector<std::uint32_t>>();
    EXPECT_EQ(sheets, std::vector<std::uint32_t>{face_sheet[q]});
  }
  std::vector<std::uint32_t> sizes = faces;
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::uint32_t>{6, 6, 8, 8, 12, 12}));
  for (std::uint32_t k = 0; k < 6; ++k) EXPECT_EQ(faces[k], c.at("surface_list")[k].at("faces").get<std::uint32_t>());
  // Six capturing sheets, each carried with one quad per hex of its layer (the face's size).
  const auto sheet_ids = ints(d, "capture_sheet_ids"), quad_offsets = ints(d, "capture_sheet_quad_offsets");
  ASSERT_EQ(sheet_ids.size(), 6u);
  EXPECT_EQ(quad_offsets.back(), 52u);
  EXPECT_EQ(explorer_array(d, "capture_sheet_quads").size(), 12u * 52);
  // Curves: one edge run each; chords of 2, 3 or 4 hexes, four of each (36 centres in all).
  const auto curve_offsets = ints(d, "feature_curve_offsets");
  ASSERT_EQ(curve_offsets.size(), 13u);
  EXPECT_EQ(curve_offsets.back(), 4u * (2 + 3 + 4));
  for (std::uint32_t k = 0; k < 12; ++k) {
    EXPECT_EQ(curve_offsets[k + 1] - curve_offsets[k], c.at("curve_list")[k].at("edges").get<std::uint32_t>());
  }
  const auto chord_ids = ints(d, "capture_chord_ids"), chord_offsets = ints(d, "capture_chord_offsets");
  ASSERT_EQ(chord_ids.size(), 12u);
  std::vector<std::uint32_t> lengths;
  for (std::size_t k = 0; k < 12; ++k) lengths.push_back(chord_offsets[k + 1] - chord_offsets[k]);
  std::sort(lengths.begin(), lengths.end());
  EXPECT_EQ(lengths, (std::vector<std::uint32_t>{2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4}));
  // Vertices: one hex centre each, half a unit inside the corner along every axis.
  EXPECT_EQ(ints(d, "feature_vertex_hex_offsets"), (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  const std::vector<double> points = explorer_array(d, "points"), centres = explorer_array(d, "feature_vertex_hex_centres");
  const auto vertices = ints(d, "feature_vertices");
  for (std::size_t k = 0; k < 8; ++k) {
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(std::abs(points[3 * vertices[k] + axis] - centres[3 * k + axis]), 0.5, 2 * point_tolerance(d));
  }
}

// The same 2 x 3 x 4 box for the fine-dual view: 104 boundary edges (the six faces' 140 grid
// edges less the 36 box-edge segments counted twice); each hex crossed by 3 sheets and 3 chords
// (72 quads and 72 chord points in all, no closed chord); every edge's sheet is the one dual to
// it and its chord runs along the edge through the edge's first hex.
TEST(ExplorerData, FineDualArraysGiveEachBoundaryEdgeItsSheetAndChord) {
  const auto s = stages(make_grid(2, 3, 4));
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  const auto ids = ints(d, "fine_edge_ids"), sheet = ints(d, "fine_edge_sheet"), chord = ints(d, "fine_edge_chord");
  ASSERT_EQ(ids.size(), 104u);
  EXPECT_EQ(ints(d, "fine_edge_points").size(), 208u);
  const auto quad_offsets = ints(d, "fine_sheet_quad_offsets"), chord_offsets = ints(d, "fine_chord_offsets");
  ASSERT_EQ(quad_offsets.size(), 2u + 3 + 4 + 1);  // 2 + 3 + 4 layers, and the CSR end
  EXPECT_EQ(quad_offsets.back(), 72u);
  ASSERT_EQ(chord_offsets.size(), 3u * 4 + 2 * 4 + 2 * 3 + 1);  // columns along x, y and z
  EXPECT_EQ(chord_offsets.back(), 72u);
  for (std::uint32_t k = 0; k + 1 < quad_offsets.size(); ++k) {
    EXPECT_EQ(quad_offsets[k + 1] - quad_offsets[k], s->dual.sheet(k).slot_count);
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const EdgeId e(ids[k]);
    EXPECT_TRUE(s->a.topo.edge_on_boundary(e));
    EXPECT_EQ(sheet[k], s->dual.sheet_of_edge(e));
    const FanSlot slot = s->a.topo.edge_fan(e)[0];
    EXPECT_EQ(chord_offsets[chord[k] + 1] - chord_offsets[chord[k]], s->dual.chord(chord[k]).length);
    EXPECT_EQ(s->dual.chord_of_slot(slot.hex(), slot.local_edge() / 4), chord[k]);
  }
}

// With `derive` off every array travels as the analysis has it, also those the page could
// rebuild (the --all-arrays page that explorer/test/derived_arrays.mjs checks the page against).
TEST(ExplorerData, WithoutDerivingEveryArrayTravels) {
  const auto s = stages(split_tets({0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1}, {0, 1, 2, 3}));
  ExplorerInputs in = inputs(*s, validation_with_hexes({}));
  in.derive = false;
  const ExplorerData d = explorer_data(in);
  for (const char* flag : {"base_complex_from_corners", "component_links_from_dual_faces",
                           "sheet_components_from_dual_faces", "relation_p_from_side_patches"})
    EXPECT_FALSE(d.meta.at("derived").at(flag).get<bool>()) << flag;
  for (const char* kept : {"link_offsets", "link_vertices", "link_closed", "dual_vertex_link", "dual_face_points",
                           "dual_face_component", "sheet_dual_faces", "component_links", "component_centroids",
                           "sheet_components"})
    EXPECT_TRUE(d.meta.at("arrays").contains(kept)) << kept;
  EXPECT_FALSE(d.meta.at("arrays").contains("component_corners"));
  EXPECT_EQ(d.meta.at("report").at("relations").at("columns").at("p").size(), s->sheets->relations().list().size());
  // The same mesh with deriving on sends the corners instead (the next test).
  EXPECT_TRUE(explorer_data(inputs(*s, validation_with_hexes({}))).meta.at("derived").at("base_complex_from_corners").get<bool>());
}

// A tet split into 4 hexes: every component one hex, every link one edge, so the page gets the
// components' corners and rebuilds the links and dual surfaces (explorer_hex_complex.h). Redone
// here as the page does it (links numbered by their ends' sorted pair), it gives back the
// analysis's links, dual vertices and polygons; Rocket's blocks keep the lists.
TEST(ExplorerData, BaseComplexThatIsTheMeshTravelsAsCorners) {
  const auto s = stages(split_tets({0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1}, {0, 1, 2, 3}));
  ASSERT_EQ(s->a.bc.component_count(), 4u);
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  ASSERT_TRUE(d.meta.at("derived").at("base_complex_from_corners").get<bool>());
  for (const char* gone : {"link_offsets", "link_vertices", "link_closed", "dual_vertex_link", "dual_face_points",
                           "dual_face_component", "sheet_dual_faces"})
    EXPECT_FALSE(d.meta.at("arrays").contains(gone)) << gone;
  EXPECT_EQ(d.meta.at("arrays").at("component_corners").at("stride").get<std::size_t>(), 8u);
  const auto corners = ints(d, "component_corners");
  ASSERT_EQ(corners.size(), 8 * s->a.topo.hex_count());
  const std::vector<double> points = explorer_array(d, "points");
  const auto near = [&](std::uint32_t id, VertexId v) {
    const Point3 p = s->a.mesh.point(v);
    return std::abs(points[3 * id] - p.x) <= point_tolerance(d) && std::abs(points[3 * id + 1] - p.y) <= point_tolerance(d) &&
           std::abs(points[3 * id + 2] - p.z) <= point_tolerance(d);
  };
  for (HexId h : s->a.topo.hexes())
    for (int k = 0; k < 8; ++k)
      EXPECT_TRUE(near(corners[8 * h.value + k], VertexId(s->a.topo.hex_vertices(h)[k])))
          << "hex " << h.value << " corner " << k << " id " << corners[8 * h.value + k] << " vertex " << s->a.topo.hex_vertices(h)[k];
  // The links as the page numbers them: the rank of each local edge's sorted end pair.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i < corners.size(); i += 8)
    for (const auto& e : cell::kEdgeVertices) {
      const std::uint32_t a = corners[i + e[0]], b = corners[i + e[1]];
      pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
  auto unique = pairs;
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  ASSERT_EQ(unique.size(), s->a.bc.link_count());
  std::vector<std::uint32_t> edge_link;
  for (const auto& p : pairs)
    edge_link.push_back(static_cast<std::uint32_t>(std::lower_bound(unique.begin(), unique.end(), p) - unique.begin()));
  const HexComplexArrays got = hex_complex_arrays(corners, edge_link, unique.size());
  for (LinkId l : s->a.bc.links()) {
    EXPECT_TRUE(near(got.link_ends[2 * l.value], s->a.bc.link(l).front)) << "link " << l.value;
    EXPECT_TRUE(near(got.link_ends[2 * l.value + 1], s->a.bc.link(l).back)) << "link " << l.value;
  }
  std::vector<std::uint32_t> vertex_link, face_points, face_component, sheet_faces{0};
  std::uint32_t base = 0;
  for (const auto& analysis : s->duals) {
    const DualSurface& dual = analysis->dual();
    for (LinkId l : dual.vertex_link) vertex_link.push_back(l.value);
    for (std::uint32_t f = 0; f < dual.surface.face_count(); ++f) {
      for (std::uint32_t v : dual.surface.face_vertices(f)) face_points.push_back(base + v);
      face_component.push_back(dual.face_component[f].value);
    }
    sheet_faces.push_back(static_cast<std::uint32_t>(face_component.size()));
    base += static_cast<std::uint32_t>(dual.vertex_link.size());
  }
  EXPECT_EQ(got.dual_vertex_link, vertex_link);
  EXPECT_EQ(got.face_points, face_points);
  EXPECT_EQ(got.face_component, face_component);
  EXPECT_EQ(got.sheet_faces, sheet_faces);
  EXPECT_EQ(got.face_offsets.back(), face_points.size());
  // Rocket's components are blocks of many hexes: the lists travel, no corners.
  const auto rocket = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  const ExplorerData r = explorer_data(inputs(*rocket, validation_with_hexes({})));
  EXPECT_FALSE(r.meta.at("derived").at("base_complex_from_corners").get<bool>());
  EXPECT_FALSE(r.meta.at("arrays").contains("component_corners"));
  EXPECT_TRUE(r.meta.at("arrays").contains("dual_face_points"));
}

TEST(ExplorerData, CheckElementsPointAtTheirHexes) {
  const auto s = stages(make_grid(3, 2, 1));
  const ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({1, 4})));
  const std::vector<double> at = explorer_array(d, "check_points");
  ASSERT_EQ(ints(d, "check_point_check"), (std::vector<std::uint32_t>{0, 0}));
  // Grid hex 1 is the unit cube [1,2] x [0,1] x [0,1]: centroid (1.5, 0.5, 0.5).
  EXPECT_NEAR(at[0], 1.5, point_tolerance(d));
  EXPECT_NEAR(at[1], 0.5, point_tolerance(d));
  EXPECT_NEAR(at[2], 0.5, point_tolerance(d));
  EXPECT_LT(point_tolerance(d), 1e-4);  // 2^16 steps over the grid's 3 units
}

TEST(ExplorerData, UnanalysedMeshCarriesBoundaryAndValidationOnly) {
  const auto s = stages(make_grid(2, 2, 2));
  ExplorerInputs in{.title = "t", .summary = "", .reason = "not manifold", .validation_json = validation_with_hexes({0}),
                    .mesh = &s->a.mesh, .topo = &s->a.topo};
  const ExplorerData d = explorer_data(in);
  EXPECT_FALSE(d.meta.at("analysed").get<bool>());
  EXPECT_EQ(d.meta.at("report").at("analysis").at("reason"), "not manifold");
  EXPECT_EQ(explorer_array(d, "boundary_quads").size(), 4 * s->a.topo.boundary_face_count());
  EXPECT_FALSE(d.meta.at("arrays").contains("link_offsets"));
  EXPECT_EQ(explorer_array(d, "check_points").size(), 3u);
}

TEST(ExplorerData, SameInputsSameBytes) {
  const auto s = stages(make_grid(2, 3, 2));
  EXPECT_EQ(explorer_payload(explorer_data(inputs(*s, validation_with_hexes({})))),
            explorer_payload(explorer_data(inputs(*s, validation_with_hexes({})))));
}

// The part made beside the constraints stage (ExplorerHeadStart) gives the same page; one made
// from another analysis's dual surfaces is not used.
TEST(ExplorerData, AHeadStartGivesTheSameBytes) {
  const auto s = stages(read_mesh(testing::shipped_corpus() / "2023_Zoccheddu_HexBox/Rocket.mesh").mesh);
  const std::string plain = explorer_payload(explorer_data(inputs(*s, validation_with_hexes({}))));
  {
    ExplorerHeadStart head_start;
    head_start.start(s->a.topo, s->a.bc, s->duals);
    head_start.start(s->a.topo, s->a.bc, s->duals);  // a second start is ignored
    EXPECT_EQ(explorer_payload(explorer_data(inputs(*s, validation_with_hexes({})), &head_start)), plain);
    EXPECT_EQ(head_start.take(s->duals), nullptr);  // explorer_data took it (work is taken once)
    // A second page from the same head start makes its arrays itself: the same bytes again.
    EXPECT_EQ(explorer_payload(explorer_data(inputs(*s, validation_with_hexes({})), &head_start)), plain);
  }
  {
    ExplorerHeadStart head_start;
    head_start.start(s->a.topo, s->a.bc, s->duals);
    EXPECT_NE(head_start.take(s->duals), nullptr);
    EXPECT_EQ(head_start.take(s->duals), nullptr);
  }
  // Stopped at once (the surfaces it had not begun are coded when the page is written): the
  // split between the head start and the writing never shows in the bytes.
  for (int round = 0; round < 3; ++round) {
    ExplorerHeadStart head_start;
    head_start.start(s->a.topo, s->a.bc, s->duals);
    head_start.wait();
    EXPECT_EQ(explorer_payload(explorer_data(inputs(*s, validation_with_hexes({})), &head_start)), plain);
  }
  const auto other = stages(make_grid(2, 1, 1));
  ExplorerHeadStart elsewhere;
  elsewhere.start(other->a.topo, other->a.bc, other->duals);
  elsewhere.wait();
  EXPECT_EQ(elsewhere.take(s->duals), nullptr);
  EXPECT_EQ(explorer_payload(explorer_data(inputs(*s, validation_with_hexes({})), &elsewhere)), plain);
  ExplorerHeadStart never_started;
  EXPECT_EQ(never_started.take(s->duals), nullptr);
}

// A payload piece by piece, as the page unpacks it: base64, gunzip, concatenated.
std::string unpacked(const std::string& payload, std::size_t* pieces = nullptr) {
  std::string raw;
  std::size_t count = 0;
  for (std::size_t at = 0; at <= payload.size(); ++count) {
    const std::size_t end = std::min(payload.find('\n', at), payload.size());
    const std::string_view text = std::string_view(payload).substr(at, end - at);
    std::string packed;
    io::Base64Reader reader(text);
    EXPECT_TRUE(reader.read(text.size() / 4 * 3 - (text.ends_with("==") ? 2 : text.ends_with("=") ? 1 : 0), packed));
    raw += io::gunzip(packed, "payload", 1u << 30);
    at = end + 1;
  }
  if (pieces != nullptr) *pieces = count;
  return raw;
}

// The payload unpacked as the page does: base64, gunzip, meta length, meta, aligned arrays.
TEST(ExplorerPage, PayloadUnpacksToTheMetaAndArrays) {
  const auto s = stages(make_grid(2, 1, 1));
  ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  d.meta["title"] = "a</script>b";
  const std::string payload = explorer_payload(d);
  EXPECT_EQ(payload.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/="),
            std::string::npos);
  const std::string page = explorer_page("<script>__HEXPROOF_EXPLORER_DATA__</script>", payload);
  EXPECT_EQ(page, "<script>" + payload + "</script>");
  std::size_t pieces = 0;
  const std::string raw = unpacked(payload, &pieces);
  EXPECT_EQ(pieces, 1u);  // a small payload is one gzip member
  std::uint32_t n = 0;
  std::memcpy(&n, raw.data(), 4);
  const nlohmann::json meta = nlohmann::json::parse(raw.substr(4, n));
  EXPECT_EQ(meta.at("title"), "a</script>b");
  EXPECT_EQ(meta, explorer_meta(d));
  // The report's lists were deferred and written straight in: the same text as the whole meta's dump().
  ASSERT_TRUE(d.deferred && !d.deferred->empty());
  EXPECT_NE(d.meta.dump(), meta.dump());  // placeholders in the meta itself
  EXPECT_EQ(raw.substr(4, n), meta.dump());
  EXPECT_EQ(raw.substr((4 + n + 3) / 4 * 4), explorer_bytes(d));
  EXPECT_THROW(explorer_page("<html>", payload), std::invalid_argument);
}

// A large payload: a first piece that ends right after the first frame's arrays, then pieces of
// kExplorerPieceBytes, which inflate back to the packed bytes.
TEST(ExplorerPage, LargePayloadSplitsAfterTheFirstFrameArrays) {
  const auto s = stages(make_grid(2, 1, 1));
  ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  ASSERT_GT(d.first_bytes, 0u);
  ASSERT_LE(d.first_bytes, d.byte_count());
  // The first frame's arrays come first: every one of them ends within first_bytes, and the
  // link chains (not drawn first on fine base complexes) start after.
  for (const char* name : {"points", "boundary_quads", "boundary_face_component", "curve_vertices", "singular_vertices",
                           "link_offsets"}) {
    const auto& e = d.meta.at("arrays").at(name);
    EXPECT_LE(e.at("offset").get<std::size_t>() + e.at("planes").get<std::size_t>() * e.at("count").get<std::size_t>(),
              d.first_bytes)
        << name;
  }
  EXPECT_GE(d.meta.at("arrays").at("link_vertices").at("offset").get<std::size_t>(), d.first_bytes);
  // Made large by a long title (in the meta, before the arrays) and arrays bytes after them.
  const std::size_t extra = 2 * kExplorerPieceBytes + 12345;
  std::string& last = d.segments.back();
  last.append(extra, '\x5a');
  for (std::size_t i = last.size() - extra; i < last.size(); i += 7) last[i] = static_cast<char>(i * 31);
  std::size_t pieces = 0;
  const std::string payload = explorer_payload(d);
  const std::string raw = unpacked(payload, &pieces);
  std::uint32_t n = 0;
  std::memcpy(&n, raw.data(), 4);
  const std::size_t base = (4 + n + 3) / 4 * 4;
  EXPECT_EQ(raw.substr(base), explorer_bytes(d));
  EXPECT_EQ(pieces, 1 + (d.byte_count() - d.first_bytes + kExplorerPieceBytes - 1) / kExplorerPieceBytes);
  // The first piece is exactly the meta and the first frame's arrays.
  const std::string first = unpacked(payload.substr(0, payload.find('\n')));
  EXPECT_EQ(first.size(), base + d.first_bytes);
  EXPECT_EQ(payload, explorer_payload(d));
}

// A meta longer than a piece (a long title) and arrays all drawn in the first frame: the pieces
// cut the meta itself, one of them straddles the meta and the arrays, and they inflate back.
TEST(ExplorerPage, AMetaLongerThanAPieceIsCutToo) {
  const auto s = stages(make_grid(2, 1, 1));
  ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  std::string title(2 * kExplorerPieceBytes + 999, 'x');
  for (std::size_t i = 0; i < title.size(); i += 13) title[i] = static_cast<char>('a' + i % 26);
  d.meta["title"] = title;
  d.first_bytes = d.byte_count();
  std::size_t pieces = 0;
  const std::string raw = unpacked(explorer_payload(d), &pieces);
  std::uint32_t n = 0;
  std::memcpy(&n, raw.data(), 4);
  ASSERT_GT(n, 2 * kExplorerPieceBytes);
  EXPECT_EQ(nlohmann::json::parse(raw.substr(4, n)), explorer_meta(d));
  const std::size_t base = (4 + n + 3) / 4 * 4;
  EXPECT_EQ(raw.substr(base), explorer_bytes(d));
  EXPECT_EQ(pieces, (base + d.byte_count() + kExplorerPieceBytes - 1) / kExplorerPieceBytes);
  EXPECT_EQ(explorer_payload_pieces(d).size(), pieces);
}

// The page file is the template with the payload in place of its placeholder, written in pieces.
TEST(ExplorerPage, TheWrittenPageIsTheTemplateWithThePayload) {
  const auto s = stages(make_grid(2, 1, 1));
  ExplorerData d = explorer_data(inputs(*s, validation_with_hexes({})));
  d.segments.back().append(kExplorerPieceBytes + 77, '\x11');  // more than one piece
  const std::string page_template = "<html><script>__HEXPROOF_EXPLORER_DATA__</script></html>\n";
  const std::filesystem::path path = testing::write_temp("explorer_page_folder", "").parent_path() / "written" / "page.html";
  write_explorer_page(page_template, d, path);
  std::ifstream in(path, std::ios::binary);
  const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(written, explorer_page(page_template, explorer_payload(d)));
  EXPECT_NE(written.find('\n'), written.rfind('\n'));  // the pieces' separator and the template's own
  EXPECT_THROW(write_explorer_page("<html>", d, path), std::invalid_argument);
}

}  // namespace
}  // namespace hexproof
