#include "reference/report/structure_report.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace hexproof {
namespace {

nlohmann::json ids(auto span) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : span) a.push_back(x.value);
  return a;
}

nlohmann::json edge_pairs(const Topology& topo, auto edges) {
  nlohmann::json a = nlohmann::json::array();
  for (EdgeId e : edges) {
    const auto v = topo.edge_vertices(e);
    a.push_back({v[0].value, v[1].value});
  }
  return a;
}

// Irregular edges by (kind, valence), e.g. "boundary_1": 12.
std::map<std::string, std::size_t> valence_histogram(const Topology& topo, const SingularityGraph& sing) {
  std::map<std::string, std::size_t> h;
  for (EdgeId e : sing.irregular_edges()) {
    ++h[std::string(topo.edge_on_boundary(e) ? "boundary_" : "interior_") + std::to_string(topo.edge_valence(e))];
  }
  return h;
}

}  // namespace

nlohmann::json singularities_json(const Topology& topo, const SingularityGraph& sing, bool lists) {
  nlohmann::json curves = nlohmann::json::array();
  std::size_t closed = 0;
  for (std::uint32_t c = 0; c < sing.curve_count(); ++c) {
    const SingularCurve& k = sing.curve(c);
    closed += k.closed;
    if (!lists) continue;
    curves.push_back(
        {{"id", c},
         {"closed", k.closed},
         {"boundary", k.on_boundary},
         {"valence", k.valence},
         {"ends", k.closed ? nlohmann::json::array() : nlohmann::json::array({k.front.value, k.back.value})},
         {"vertices", ids(sing.curve_vertices(c))},
         {"edges", ids(sing.curve_edges(c))}});
  }
  nlohmann::json out = {{"edges", sing.irregular_edges().size()},
                        {"vertices", sing.singular_vertices().size()},
                        {"edges_by_valence", valence_histogram(topo, sing)},
                        {"curve_count", sing.curve_count()},
                        {"closed_curves", closed},
                        {"open_curves", sing.curve_count() - closed},
                        {"kind_change_vertices", ids(sing.kind_change_vertices())}};
  if (lists) {
    out["singular_vertex_list"] = ids(sing.singular_vertices());
    out["curves"] = std::move(curves);
  }
  return out;
}

nlohmann::json base_complex_json(const Topology& topo, const BaseComplex& bc, bool lists) {
  nlohmann::json components = nlohmann::json::array();
  std::size_t cubes = 0, rings = 0, others = 0;
  for (std::uint32_t c = 0; c < bc.component_count(); ++c) {
    const ComponentInfo& info = bc.component(c);
    cubes += info.kind == ComponentKind::kCube;
    rings += info.kind == ComponentKind::kRing;
    others += info.kind == ComponentKind::kOther;
    if (!lists) continue;
    nlohmann::json directions = nlohmann::json::array();
    for (std::uint32_t d = 0; d < info.directions && d < 3; ++d) {
      const auto links = bc.component_direction_links(c, d);
      directions.push_back(std::vector<std::uint32_t>(links.begin(), links.end()));
    }
    nlohmann::json entry = {
        {"id", c},
        {"kind", component_kind_name(info.kind)},
        {"corners", info.corners},
        {"directions", info.directions},
        {"touches_itself", info.touches_itself},
        {"hex_count", bc.component_hexes(c).size()},
        {"hexes", ids(bc.component_hexes(c))},
        {"patches", std::vector<std::uint32_t>(bc.component_patches(c).begin(), bc.component_patches(c).end())},
        {"links", std::vector<std::uint32_t>(bc.component_links(c).begin(), bc.component_links(c).end())},
        {"direction_links", directions}};
    if (info.kind == ComponentKind::kOther) entry["reason"] = info.reason;
    components.push_back(std::move(entry));
  }
  nlohmann::json patches = nlohmann::json::array();
  for (std::uint32_t p = 0; lists && p < bc.patch_count(); ++p) {
    const auto sides = bc.patch_components(p);
    nlohmann::json side_json = nlohmann::json::array();
    for (std::uint32_t s : sides)
      side_json.push_back(s == BaseComplex::kBoundarySide ? nlohmann::json("boundary") : nlohmann::json(s));
    nlohmann::json quads = nlohmann::json::array();
    for (FaceId f : bc.patch_faces(p)) quads.push_back(ids(topo.face_vertices(f)));
    patches.push_back({{"id", p},
                       {"components", side_json},
                       {"links", std::vector<std::uint32_t>(bc.patch_links(p).begin(), bc.patch_links(p).end())},
                       {"face_count", bc.patch_faces(p).size()},
                       {"faces", ids(bc.patch_faces(p))},
                       {"quads", quads}});
  }
  nlohmann::json links = nlohmann::json::array();
  for (std::uint32_t l = 0; lists && l < bc.link_count(); ++l) {
    const Link& k = bc.link(l);
    links.push_back(
        {{"id", l},
         {"closed", k.closed},
         {"ends", k.closed ? nlohmann::json::array() : nlohmann::json::array({k.front.value, k.back.value})},
         {"edge_count", bc.link_edges(l).size()},
         {"edges", edge_pairs(topo, bc.link_edges(l))}});
  }
  std::size_t smallest = 0, largest = 0;
  for (std::uint32_t c = 0; c < bc.component_count(); ++c) {
    const std::size_t n = bc.component_hexes(c).size();
    smallest = c == 0 ? n : std::min(smallest, n);
    largest = std::max(largest, n);
  }
  nlohmann::json out = {{"corners", bc.corner_count()},
                        {"links", bc.link_count()},
                        {"patches", bc.patch_count()},
                        {"components", bc.component_count()},
                        {"separation_faces", bc.separation_face_count()},
                        {"complex_faces", bc.complex_face_count()},
                        {"complex_edges", bc.complex_edge_count()},
                        {"component_kinds", {{"cube", cubes}, {"ring", rings}, {"other", others}}},
                        {"component_size", {{"min", smallest}, {"max", largest}}}};
  if (lists) {
    out["corner_list"] = ids(bc.corners());
    out["component_list"] = std::move(components);
    out["patch_list"] = std::move(patches);
    out["link_list"] = std::move(links);
  }
  return out;
}

std::string structure_summary(const Topology& topo, const SingularityGraph& sing, const BaseComplex& bc) {
  std::ostringstream out;
  out << "singular edges: " << sing.irregular_edges().size();
  const auto hist = valence_histogram(topo, sing);
  if (!hist.empty()) {
    out << " (";
    bool first = true;
    for (const auto& [k, n] : hist) {
      out << (first ? "" : ", ") << k.substr(0, k.find('_')) << " valence " << k.substr(k.find('_') + 1) << ": " << n;
      first = false;
    }
    out << ")";
  }
  std::size_t closed = 0;
  for (std::uint32_t c = 0; c < sing.curve_count(); ++c) closed += sing.curve(c).closed;
  out << "\nsingular vertices: " << sing.singular_vertices().size() << "\nsingular curves: " << sing.curve_count()
      << " (" << sing.curve_count() - closed << " open, " << closed << " closed)\n";
  std::size_t smallest = 0, largest = 0, others = 0;
  for (std::uint32_t c = 0; c < bc.component_count(); ++c) {
    const std::size_t n = bc.component_hexes(c).size();
    smallest = c == 0 ? n : std::min(smallest, n);
    largest = std::max(largest, n);
    others += bc.component(c).kind == ComponentKind::kOther;
  }
  out << "base complex: V_B " << bc.corner_count() << ", E_B " << bc.link_count() << ", F_B " << bc.patch_count()
      << ", H_B " << bc.component_count() << " (component sizes " << smallest << ".." << largest << " hexes)\n";
  if (others > 0) {
    out << "components neither cube-like nor ring-like: " << others << " (see base_complex.component_list[].reason)\n";
  }
  return out.str();
}

}  // namespace hexproof
