#include "properties/structure_properties.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace hexproof::properties {
namespace {
std::string str(std::size_t x) { return std::to_string(x); }
}  // namespace

std::string components_partition_hexes(const Topology& topo, const BaseComplex& bc) {
  std::vector<std::uint32_t> seen(topo.hex_count(), 0);
  for (ComponentId c : bc.components()) {
    for (HexId h : bc.component_hexes(c)) {
      if (bc.component_of_hex(h) != c)
        return "hex " + str(h.value) + " listed in component " + str(c.value) + " but mapped elsewhere";
      ++seen[h.value];
    }
  }
  for (std::uint32_t h = 0; h < topo.hex_count(); ++h) {
    if (seen[h] != 1) return "hex " + str(h) + " is in " + str(seen[h]) + " components";
  }
  return {};
}

std::string patches_have_consistent_sides(const Topology& topo, const BaseComplex& bc) {
  std::size_t faces = 0;
  for (PatchId p : bc.patches()) {
    const auto sides = bc.patch_components(p);
    for (FaceId f : bc.patch_faces(p)) {
      ++faces;
      if (bc.patch_of_face(f) != p)
        return "face " + str(f.value) + " listed in patch " + str(p.value) + " but mapped elsewhere";
      const auto hf = topo.face_halffaces(f);
      std::array<ComponentId, 2> s = {bc.component_of_hex(hf[0].hex()),
                                      hf.size() == 2 ? bc.component_of_hex(hf[1].hex()) : ComponentId(BaseComplex::kBoundarySide)};
      if (s[1] < s[0]) std::swap(s[0], s[1]);
      if (s != sides) return "patch " + str(p.value) + " has other sides at face " + str(f.value);
    }
  }
  if (faces != bc.complex_face_count())
    return "patches hold " + str(faces) + " faces, the complex " + str(bc.complex_face_count());
  for (FaceId f : topo.faces()) {
    if (topo.face_on_boundary(f) && !bc.face_in_complex(f))
      return "boundary face " + str(f.value) + " not in the complex";
  }
  return {};
}

bool base_complex_is_cell_complex(const Topology& topo, const BaseComplex& bc) {
  for (ComponentId c : bc.components()) {
    if (bc.component(c).kind != ComponentKind::kCube || bc.component(c).touches_itself) return false;
  }
  for (LinkId l : bc.links()) {
    if (bc.link(l).closed) return false;
  }
  for (PatchId p : bc.patches()) {
    std::set<std::uint32_t> v, e;
    for (FaceId f : bc.patch_faces(p)) {
      for (VertexId x : topo.face_vertices(f)) v.insert(x.value);
      for (EdgeId x : topo.face_edges(f)) e.insert(x.value);
    }
    const auto chi = static_cast<std::int64_t>(v.size()) - static_cast<std::int64_t>(e.size()) +
                     static_cast<std::int64_t>(bc.patch_faces(p).size());
    if (chi != 1) return false;  // not a disc
  }
  return true;
}

std::string euler_identity_on_cell_complexes(const Topology& topo, const BaseComplex& bc) {
  if (!base_complex_is_cell_complex(topo, bc)) return {};
  std::size_t used = 0;
  for (VertexId v : topo.vertices()) used += !topo.vertex_hexes(v).empty();
  const auto mesh_chi = static_cast<std::int64_t>(used) - static_cast<std::int64_t>(topo.edge_count()) +
                        static_cast<std::int64_t>(topo.face_count()) - static_cast<std::int64_t>(topo.hex_count());
  const auto bc_chi = static_cast<std::int64_t>(bc.corner_count()) - static_cast<std::int64_t>(bc.link_count()) +
                      static_cast<std::int64_t>(bc.patch_count()) - static_cast<std::int64_t>(bc.component_count());
  if (mesh_chi != bc_chi)
    return "V_B - E_B + F_B - H_B = " + std::to_string(bc_chi) + " but the mesh has " + std::to_string(mesh_chi);
  return {};
}

std::string singular_curves_are_uniform_chains(const Topology& topo, const SingularityGraph& sing) {
  for (CurveId c : sing.curves()) {
    const auto edges = sing.curve_edges(c);
    const auto verts = sing.curve_vertices(c);
    for (std::size_t i = 0; i < edges.size(); ++i) {
      if (!sing.edge_irregular(edges[i])) return "curve " + str(c.value) + " has a regular edge";
      if (topo.edge_valence(edges[i]) != sing.curve(c).valence) return "curve " + str(c.value) + " mixes valences";
      if (topo.edge_on_boundary(edges[i]) != sing.curve(c).on_boundary)
        return "curve " + str(c.value) + " mixes boundary status";
      const auto ends = topo.edge_vertices(edges[i]);
      const VertexId a = verts[i], b = verts[(i + 1) % verts.size()];
      if (!((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)))
        return "curve " + str(c.value) + " is not a chain";
    }
    for (std::size_t i = 1; i + 1 < verts.size(); ++i) {
      if (sing.vertex_singular(verts[i])) return "curve " + str(c.value) + " passes through a singular vertex";
    }
  }
  return {};
}

std::string chords_lie_on_their_two_sheets(const Topology& topo, const FineDual& dual) {
  for (HexId h : topo.hexes()) {
    for (int a = 0; a < 3; ++a) {
      const std::uint32_t c = dual.chord_of_slot(h, a);
      std::array<std::uint32_t, 2> s = {dual.sheet_of_slot(h, (a + 1) % 3),
                                        dual.sheet_of_slot(h, (a + 2) % 3)};
      if (s[1] < s[0]) std::swap(s[0], s[1]);
      if (dual.chord(c).sheets != s) return "chord " + str(c) + " leaves its sheets at hex " + str(h.value);
    }
  }
  for (std::uint32_t c = 0; c < dual.chord_count(); ++c) {
    const auto hexes = dual.chord_hexes(c);
    for (std::size_t i = 1; i < hexes.size(); ++i) {
      if (hexes[i] == hexes[i - 1]) return "chord " + str(c) + " visits hex " + str(hexes[i].value) + " twice in a row";
    }
  }
  return {};
}

std::string sheets_closed_or_reach_boundary(const Topology& topo, const FineDual& dual) {
  std::vector<std::uint8_t> has_boundary(dual.sheet_count(), 0);
  for (EdgeId e : topo.edges()) {
    if (topo.edge_on_boundary(e)) has_boundary[dual.sheet_of_edge(e)] = 1;
  }
  for (std::uint32_t s = 0; s < dual.sheet_count(); ++s) {
    if (dual.sheet(s).closed == (has_boundary[s] != 0))
      return "sheet " + str(s) + ": closed flag disagrees with its edges";
    if (has_boundary[s] && dual.sheet(s).boundary_loops == 0)
      return "sheet " + str(s) + " meets the boundary in no loop";
  }
  return {};
}

std::string main_sheets_cover_and_are_irredundant(const BaseComplex& bc, const SheetDecomposition& d) {
  const auto& main = d.main().main;
  std::vector<std::uint32_t> count(bc.component_count(), 0), on_some(bc.component_count(), 0);
  for (std::uint32_t s = 0; s < d.sheets().sheet_count(); ++s) {
    for (std::uint32_t c : d.sheets().components(SheetId(s)).raw()) on_some[c] = 1;
  }
  for (const SheetId s : main) {
    for (std::uint32_t c : d.sheets().components(s).raw()) ++count[c];
  }
  for (ComponentId c : bc.components()) {
    if (on_some[c.value] && count[c.value] == 0) return "component " + str(c.value) + " is not covered by the main sheets";
  }
  if (d.profile() != MetricProfile::kPaper) return {};
  for (const SheetId s : main) {
    const auto comps = d.sheets().components(s).raw();
    if (std::all_of(comps.begin(), comps.end(), [&](std::uint32_t c) { return count[c] >= 2; })) {
      return "main sheet " + str(s.value) + " is removable";
    }
  }
  return {};
}

std::string matrix_symmetric_nonnegative(const SheetDecomposition& d) {
  const SheetDecomposition::Matrix& m = d.matrix();
  for (const SheetDecomposition::Relation& r : d.relations().list()) {
    const std::string at = "(" + str(r.a.value) + ", " + str(r.b.value) + ")";
    if (m.entry(r.a, r.b) != m.entry(r.b, r.a)) return "M is not symmetric at " + at;
    if (m.entry(r.a, r.b) < 0) return "negative entry at " + at;
  }
  for (double c : d.main().all_metrics.diagonal) {
    if (c < 0) return "negative diagonal entry";
  }
  const double n = static_cast<double>(d.sheets().sheet_count());
  if (d.profile() == MetricProfile::kPaper && d.main().all_metrics.frobenius + 1e-12 < std::sqrt(n)) {
    return "||M||_F = " + std::to_string(d.main().all_metrics.frobenius) + " < sqrt(n)";
  }
  return {};
}

std::string main_off_diagonal_norm_bounded(const SheetDecomposition& d) {
  if (d.main().main_metrics.off_diagonal_frobenius > d.main().all_metrics.off_diagonal_frobenius + 1e-12) {
    return "main off-diagonal norm exceeds the full one";
  }
  return {};
}

}  // namespace hexproof::properties
