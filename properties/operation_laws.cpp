#include "properties/operation_laws.h"

#include <algorithm>
#include <cmath>

#include "generators/dice.h"
#include "generators/extract.h"
#include "generators/perturb.h"
#include "generators/pillow.h"
#include "generators/relabel.h"
#include "properties/mesh_analysis.h"
#include "reference/common/union_find.h"
#include "reference/mesh/reference_cell.h"
#include "validators/validate.h"

using namespace hexproof::detail;

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof::properties {
namespace {

std::string str(std::uint64_t x) { return std::to_string(x); }
bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

ValidationReport validation_of(const HexMesh& m, bool geometry = true) {
  ValidateOptions o;
  o.geometry = geometry;
  return validate(m, Topology::build(m), o);
}

std::string must_be_valid(const HexMesh& m, const char* what, bool geometry = true) {
  const ValidationReport r = validation_of(m, geometry);
  if (r.valid()) return {};
  std::string s = what;
  s += " is not valid:";
  for (const CheckResult& c : r.checks) {
    if (c.failed()) {
      s += " ";
      s += c.name;
    }
  }
  return s;
}

// Vertices of the mesh with all the fine counts the laws talk about.
struct FineCounts {
  std::uint64_t vertices = 0, edges = 0, faces = 0, hexes = 0, boundary_faces = 0;
  std::int64_t euler() const {
    return static_cast<std::int64_t>(vertices) - static_cast<std::int64_t>(edges) + static_cast<std::int64_t>(faces) -
           static_cast<std::int64_t>(hexes);
  }
};
FineCounts fine_counts(const HexMesh& m) {
  const Topology t = Topology::build(m);
  FineCounts c;
  for (VertexId v : t.vertices()) c.vertices += !t.vertex_hexes(v).empty();
  c.edges = t.edge_count();
  c.faces = t.face_count();
  c.hexes = t.hex_count();
  c.boundary_faces = t.boundary_face_count();
  return c;
}

// Groups of the given quads (vertex quadruples) connected through shared vertices.
std::size_t vertex_connected_groups(const std::vector<std::array<VertexId, 4>>& quads, std::size_t vertex_count) {
  UnionFind uf(quads.size());
  std::vector<std::uint32_t> first(vertex_count, 0xFFFFFFFFu);
  for (std::uint32_t q = 0; q < quads.size(); ++q) {
    for (VertexId v : quads[q]) {
      if (first[v.value] == 0xFFFFFFFFu) {
        first[v.value] = q;
      } else {
        uf.unite(first[v.value], q);
      }
    }
  }
  std::size_t groups = 0;
  for (std::uint32_t q = 0; q < quads.size(); ++q) groups += uf.find(q) == q;
  return groups;
}

// A vertex w >= first_new joined to `a` by a hex edge of m, at the given point (or any, when
// `at` is null). 0xFFFFFFFF when there is none.
std::uint32_t new_neighbour(const HexMesh& m, std::uint32_t a, std::uint32_t first_new, const double* at) {
  for (HexId h : m.hexes()) {
    const auto hv = m.hex(h);
    for (const auto& e : cell::kEdgeVertices) {
      for (int side = 0; side < 2; ++side) {
        if (hv[e[side]] != a) continue;
        const std::uint32_t w = hv[e[side ^ 1]];
        if (w < first_new) continue;
        if (!at) return w;
        bool same = true;
        for (int d = 0; d < 3; ++d) same &= std::abs(m.coords[3 * w + d] - at[d]) < 1e-9;
        if (same) return w;
      }
    }
  }
  return 0xFFFFFFFFu;
}

}  // namespace

StructureFingerprint structure_fingerprint(const HexMesh& mesh) {
  const auto a = analyse_mesh(mesh);
  StructureFingerprint f;
  f.vertices = a->mesh.vertex_count();
  f.hexes = a->mesh.hex_count();
  f.irregular_edges = a->sing.irregular_edges().size();
  f.singular_vertices = a->sing.singular_vertices().size();
  f.curves = a->sing.curve_count();
  f.corners = a->bc.corner_count();
  f.links = a->bc.link_count();
  f.patches = a->bc.patch_count();
  f.components = a->bc.component_count();
  f.dual_sheets = a->dual.sheet_count();
  f.chords = a->dual.chord_count();
  const SheetDecomposition& d = *a->sheets;
  f.sheets = d.sheets().sheet_count();
  f.main_sheets = d.main().main.size();
  for (std::uint32_t s = 0; s < f.sheets; ++s) {
    f.sheet_sizes.push_back(d.sheets().components(SheetId(s)).size());
    f.i2 += d.sheets().i2(SheetId(s));
    f.i3 += d.sheets().i3(SheetId(s));
  }
  std::sort(f.sheet_sizes.begin(), f.sheet_sizes.end());
  f.complexity_all = d.main().all_metrics.frobenius;
  f.complexity_main = d.main().main_metrics.frobenius;
  f.effectiveness = d.main().effectiveness;
  return f;
}

std::string compare_fingerprints(const StructureFingerprint& a, const StructureFingerprint& b, FingerprintScope scope) {
  const auto field = [](const char* name, std::uint64_t x, std::uint64_t y) {
    return x == y ? std::string() : std::string(name) + " " + str(x) + " became " + str(y);
  };
  std::string v;
  const auto first = [&](std::string s) {
    if (v.empty()) v = std::move(s);
  };
  if (scope != FingerprintScope::kBaseComplex) {
    first(field("vertices", a.vertices, b.vertices));
    first(field("hexes", a.hexes, b.hexes));
    first(field("irregular edges", a.irregular_edges, b.irregular_edges));
    first(field("dual sheets", a.dual_sheets, b.dual_sheets));
    first(field("chords", a.chords, b.chords));
  }
  first(field("singular vertices", a.singular_vertices, b.singular_vertices));
  first(field("singular curves", a.curves, b.curves));
  first(field("corners", a.corners, b.corners));
  first(field("links", a.links, b.links));
  first(field("patches", a.patches, b.patches));
  first(field("components", a.components, b.components));
  first(field("base-complex sheets", a.sheets, b.sheets));
  first(field("I2", a.i2, b.i2));
  first(field("I3", a.i3, b.i3));
  if (a.sheet_sizes != b.sheet_sizes) first("the sheets' component counts changed");
  if (!close(a.complexity_all, b.complexity_all)) first("||M||_F changed");
  if (scope == FingerprintScope::kEverything) {
    first(field("main sheets", a.main_sheets, b.main_sheets));
    if (!close(a.complexity_main, b.complexity_main)) first("||M_main||_F changed");
    if (!close(a.effectiveness, b.effectiveness)) first("effectiveness changed");
  }
  return v;
}

std::string invariant_under_relabel(const HexMesh& mesh, std::uint64_t seed) {
  const std::string v = compare_fingerprints(structure_fingerprint(mesh), structure_fingerprint(relabel(mesh, seed)),
                                             FingerprintScope::kUpToLabels);
  return v.empty() ? v : "relabel: " + v;
}

std::string invariant_under_rigid_motion(const HexMesh& mesh, double angle) {
  HexMesh moved = mesh;
  const double c = std::cos(angle), s = std::sin(angle);
  for (std::size_t v = 0; v < moved.vertex_count(); ++v) {
    const double x = mesh.coords[3 * v], y = mesh.coords[3 * v + 1], z = mesh.coords[3 * v + 2];
    moved.coords[3 * v] = c * x - s * z + 3.5;
    moved.coords[3 * v + 1] = y - 1.25;
    moved.coords[3 * v + 2] = s * x + c * z + 0.5;
  }
  const std::string v =
      compare_fingerprints(structure_fingerprint(mesh), structure_fingerprint(moved), FingerprintScope::kEverything);
  return v.empty() ? v : "rigid motion: " + v;
}

std::string invariant_under_perturb(const HexMesh& mesh, double amplitude, std::uint64_t seed) {
  const HexMesh moved = perturb(mesh, amplitude, seed);
  if (auto v = must_be_valid(moved, "the perturbed mesh"); !v.empty()) return v;
  const std::string v =
      compare_fingerprints(structure_fingerprint(mesh), structure_fingerprint(moved), FingerprintScope::kEverything);
  return v.empty() ? v : "perturb: " + v;
}

std::string invariant_under_mirror(const HexMesh& mesh, int axis) {
  const HexMesh m = mirror(mesh, axis);
  const ValidationReport r = validation_of(m);
  if (r.quality.inverted != 0) return "mirror: " + str(r.quality.inverted) + " inverted hexes";
  const std::string v =
      compare_fingerprints(structure_fingerprint(mesh), structure_fingerprint(m), FingerprintScope::kEverything);
  return v.empty() ? v : "mirror: " + v;
}

std::string base_complex_invariant_under_dice(const HexMesh& mesh, std::uint32_t k) {
  const StructureFingerprint a = structure_fingerprint(mesh), b = structure_fingerprint(dice(mesh, k));
  if (auto v = compare_fingerprints(a, b, FingerprintScope::kBaseComplex); !v.empty()) return "dice: " + v;
  if (b.dual_sheets < a.dual_sheets || b.chords < a.chords) return "dice: fewer fine sheets or chords";
  return {};
}

std::string validation_invariant_under_relabel(const HexMesh& mesh, std::uint64_t seed) {
  const ValidationReport a = validation_of(mesh), b = validation_of(relabel(mesh, seed));
  if (a.valid() != b.valid()) return "relabel changes the verdict";
  if (a.euler_volume != b.euler_volume) return "relabel changes the volume's Euler characteristic";
  auto ea = a.euler_boundary, eb = b.euler_boundary;
  std::sort(ea.begin(), ea.end());
  std::sort(eb.begin(), eb.end());
  if (ea != eb) return "relabel changes the boundary's Euler characteristics";
  if (a.quality.inverted != b.quality.inverted) return "relabel changes the inverted count";
  if (!close(a.quality.min_scaled_jacobian, b.quality.min_scaled_jacobian) ||
      !close(a.quality.max_scaled_jacobian, b.quality.max_scaled_jacobian))
    return "relabel changes the scaled Jacobian extremes";
  return {};
}

std::string padding_moves_boundary_singularities_inside(const HexMesh& mesh) {
  const auto before = analyse_mesh(mesh);
  const HexMesh padded = pad(mesh);
  if (auto v = must_be_valid(padded, "the padded mesh", false); !v.empty()) return v;
  const auto after = analyse_mesh(padded);
  for (EdgeId e : after->sing.irregular_edges()) {
    if (after->topo.edge_on_boundary(e)) return "padded mesh has an irregular boundary edge " + str(e.value);
  }
  std::vector<std::array<VertexId, 4>> quads;
  for (FaceId f : before->topo.faces()) {
    if (before->topo.face_on_boundary(f)) quads.push_back(before->topo.face_vertices(f));
  }
  const std::size_t shells = vertex_connected_groups(quads, mesh.vertex_count());
  if (after->dual.sheet_count() != before->dual.sheet_count() + shells)
    return "padding adds " + str(after->dual.sheet_count() - before->dual.sheet_count()) + " sheets for " +
           str(shells) + " boundary components";
  if (padded.hex_count() != mesh.hex_count() + quads.size())
    return "padding adds " + str(padded.hex_count() - mesh.hex_count()) + " hexes for " + str(quads.size()) +
           " boundary quads";
  return {};
}

std::string pillow_adds_sheets_and_hexes(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink) {
  const HexMesh out = pillow(mesh, shrink);
  if (!validation_of(out, false).valid()) return {};  // a pinched shrink set: the law does not apply
  const Topology topo = Topology::build(mesh);
  std::vector<std::array<VertexId, 4>> quads;
  std::vector<std::uint8_t> on_quad(mesh.vertex_count(), 0);
  for (FaceId f : topo.faces()) {
    const auto hf = topo.face_halffaces(f);
    const bool pillowed =
        hf.size() == 1 ? shrink[hf[0].hex().value] != 0 : shrink[hf[0].hex().value] != shrink[hf[1].hex().value];
    if (!pillowed) continue;
    quads.push_back(topo.face_vertices(f));
    for (VertexId v : quads.back()) on_quad[v.value] = 1;
  }
  const std::size_t groups = vertex_connected_groups(quads, mesh.vertex_count());
  const auto before = analyse_mesh(mesh);
  const auto after = analyse_mesh(out);
  if (out.hex_count() != mesh.hex_count() + quads.size())
    return "pillow adds " + str(out.hex_count() - mesh.hex_count()) + " hexes for " + str(quads.size()) + " quads";
  const auto copies = static_cast<std::size_t>(std::count(on_quad.begin(), on_quad.end(), 1));
  if (out.vertex_count() != mesh.vertex_count() + copies)
    return "pillow adds " + str(out.vertex_count() - mesh.vertex_count()) + " vertices for " + str(copies) +
           " quad vertices";
  if (after->dual.sheet_count() != before->dual.sheet_count() + groups)
    return "pillow adds " + str(after->dual.sheet_count() - before->dual.sheet_count()) + " sheets for " + str(groups) +
           " groups of pillowed quads";
  return {};
}

std::string dice_multiplies_counts(const HexMesh& mesh, std::uint32_t k) {
  const HexMesh out = dice(mesh, k);
  if (auto v = must_be_valid(out, "the diced mesh"); !v.empty()) return v;
  const FineCounts a = fine_counts(mesh), b = fine_counts(out);
  const std::uint64_t j = k - 1;
  if (b.hexes != k * k * k * a.hexes) return "dice " + str(k) + ": " + str(a.hexes) + " hexes became " + str(b.hexes);
  const std::uint64_t v = a.vertices + j * a.edges + j * j * a.faces + j * j * j * a.hexes;
  if (b.vertices != v) return "dice " + str(k) + ": " + str(b.vertices) + " vertices, expected " + str(v);
  if (b.boundary_faces != k * k * a.boundary_faces) return "dice " + str(k) + ": boundary quads not multiplied by k^2";
  if (b.euler() != a.euler()) return "dice " + str(k) + " changes the Euler characteristic";
  return {};
}

std::string dice_one_sheet_scales_its_hexes(const HexMesh& mesh, std::uint32_t sheet, std::uint32_t k) {
  const auto a = analyse_mesh(mesh);
  if (sheet >= a->dual.sheet_count()) return "no sheet " + str(sheet);
  std::vector<std::uint8_t> flags(a->dual.sheet_count(), 0);
  flags[sheet] = 1;
  const HexMesh out = dice(mesh, k, flags);
  if (auto v = must_be_valid(out, "the diced mesh"); !v.empty()) return v;
  std::uint64_t expected = 0;
  for (HexId h : mesh.hexes()) {
    std::uint64_t x = 1;
    for (int ax = 0; ax < 3; ++ax) x *= a->dual.sheet_of_slot(h, ax) == sheet ? k : 1;
    expected += x;
  }
  if (out.hex_count() != expected)
    return "dicing sheet " + str(sheet) + " " + str(k) + " times gives " + str(out.hex_count()) + " hexes, expected " +
           str(expected);
  const auto b = analyse_mesh(out);
  const std::size_t grown = b->dual.sheet_count() - a->dual.sheet_count();
  if (b->dual.sheet_count() < a->dual.sheet_count() || grown > k - 1)
    return "dicing one sheet " + str(k) + " times changes the sheet count by " +
           std::to_string(static_cast<std::int64_t>(b->dual.sheet_count()) -
                          static_cast<std::int64_t>(a->dual.sheet_count()));
  if (a->dual.sheet(sheet).orientable && grown != k - 1)
    return "dicing orientable sheet " + str(sheet) + " " + str(k) + " times adds " + str(grown) + " sheets";
  return {};
}

std::string extract_undoes_dice(const HexMesh& mesh, std::uint32_t sheet) {
  const auto a = analyse_mesh(mesh);
  if (sheet >= a->dual.sheet_count()) return "no sheet " + str(sheet);
  // Diced in two, a one-sided (Moebius) sheet stays one sheet that runs round twice: the copy
  // through a-m also holds m-b, and extracting it is rightly refused (two of its edges meet at
  // m). The law is about the orientable sheets, which dicing splits into two.
  if (!a->dual.sheet(sheet).orientable) return {};
  // An edge a-b of the sheet.
  std::uint32_t ea = 0, eb = 0;
  for (EdgeId e : a->topo.edges()) {
    if (a->dual.sheet_of_edge(e) == sheet) {
      ea = a->topo.edge_vertices(e)[0].value;
      eb = a->topo.edge_vertices(e)[1].value;
      break;
    }
  }
  try {
    (void)extract_sheet(mesh, ea, eb);
  } catch (const ExtractionRefused&) {
    return {};  // the sheet itself cannot be collapsed: the law does not apply
  }
  std::vector<std::uint8_t> flags(a->dual.sheet_count(), 0);
  flags[sheet] = 1;
  const HexMesh diced = dice(mesh, 2, flags);
  double mid[3];
  for (int d = 0; d < 3; ++d) mid[d] = 0.5 * (mesh.coords[3 * ea + d] + mesh.coords[3 * eb + d]);
  const std::uint32_t m = new_neighbour(diced, ea, static_cast<std::uint32_t>(mesh.vertex_count()), mid);
  if (m == 0xFFFFFFFFu) return "dicing left no midpoint on edge " + str(ea) + "-" + str(eb);
  HexMesh back;
  try {
    back = extract_sheet(diced, ea, m);
  } catch (const ExtractionRefused& e) {
    return std::string("extracting the diced copy is refused: ") + e.what();
  }
  if (back.hex_count() != mesh.hex_count() || back.vertex_count() != mesh.vertex_count())
    return "extract after dice gives " + str(back.hex_count()) + " hexes and " + str(back.vertex_count()) +
           " vertices, the original has " + str(mesh.hex_count()) + " and " + str(mesh.vertex_count());
  const std::string v =
      compare_fingerprints(structure_fingerprint(mesh), structure_fingerprint(back), FingerprintScope::kUpToLabels);
  return v.empty() ? v : "extract after dice: " + v;
}

std::string extract_undoes_padding(const HexMesh& mesh) {
  const Topology topo = Topology::build(mesh);
  std::uint32_t v = 0xFFFFFFFFu;
  for (std::uint32_t x = 0; x < topo.vertex_count() && v == 0xFFFFFFFFu; ++x) {
    if (topo.vertex_on_boundary(VertexId(x))) v = x;
  }
  if (v == 0xFFFFFFFFu) return "the mesh has no boundary vertex";
  const HexMesh padded = pad(mesh);
  const std::uint32_t w = new_neighbour(padded, v, static_cast<std::uint32_t>(mesh.vertex_count()), nullptr);
  if (w == 0xFFFFFFFFu) return "padding gave boundary vertex " + str(v) + " no inner copy";
  HexMesh back;
  try {
    back = extract_sheet(padded, v, w);
  } catch (const ExtractionRefused& e) {
    return std::string("extracting the padding layer is refused: ") + e.what();
  }
  if (back.hex_count() != mesh.hex_count() || back.vertex_count() != mesh.vertex_count())
    return "extract after pad gives " + str(back.hex_count()) + " hexes and " + str(back.vertex_count()) + " vertices";
  const std::string d =
      compare_fingerprints(structure_fingerprint(mesh), structure_fingerprint(back), FingerprintScope::kUpToLabels);
  return d.empty() ? d : "extract after pad: " + d;
}

}  // namespace hexproof::properties
