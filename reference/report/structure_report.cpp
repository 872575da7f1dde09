#include "reference/report/structure_report.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

// "ends": [front, back] of an open curve or link, [] of a closed one.
void write_ends(JsonWriter& w, bool closed, VertexId front, VertexId back) {
  w.key("ends");
  w.begin_array();
  if (!closed) {
    w.value(front.value);
    w.value(back.value);
  }
  w.end_array();
}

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
  // Counted by (on the boundary, valence) first, named once per bin: a key string per edge was a
  // millisecond on a 40k-edge singular graph.
  std::vector<std::size_t> counts[2];
  for (EdgeId e : sing.irregular_edges()) {
    std::vector<std::size_t>& c = counts[topo.edge_on_boundary(e) ? 1 : 0];
    const std::size_t v = topo.edge_valence(e);
    if (v >= c.size()) c.resize(v + 1, 0);
    ++c[v];
  }
  std::map<std::string, std::size_t> h;
  for (int b = 0; b < 2; ++b)
    for (std::size_t v = 0; v < counts[b].size(); ++v)
      if (counts[b][v] > 0) h[std::string(b == 1 ? "boundary_" : "interior_") + std::to_string(v)] = counts[b][v];
  return h;
}

}  // namespace

namespace {

void write_curve(JsonWriter& w, const SingularityGraph& sing, CurveId c) {
  const SingularCurve& k = sing.curve(c);
  w.begin_object();
  w.key("boundary");
  w.value(k.on_boundary);
  w.key("closed");
  w.value(k.closed);
  w.key("edges");
  w.array(sing.curve_edges(c));
  write_ends(w, k.closed, k.front, k.back);
  w.key("id");
  w.value(c.value);
  w.key("valence");
  w.value(k.valence);
  w.key("vertices");
  w.array(sing.curve_vertices(c));
  w.end_object();
}

}  // namespace

nlohmann::json singularities_json(const Topology& topo, const SingularityGraph& sing, bool lists,
                                  DeferredJson* deferred) {
  std::size_t closed = 0;
  for (CurveId c : sing.curves()) closed += sing.curve(c).closed;
  nlohmann::json out = {{"edges", sing.irregular_edges().size()},
                        {"vertices", sing.singular_vertices().size()},
                        {"edges_by_valence", valence_histogram(topo, sing)},
                        {"curve_count", sing.curve_count()},
                        {"closed_curves", closed},
                        {"open_curves", sing.curve_count() - closed},
                        {"kind_change_vertices", ids(sing.kind_change_vertices())}};
  if (lists) {
    out["singular_vertex_list"] = ids(sing.singular_vertices());
    // The writer runs when the report is written: `sing` must outlive `deferred`.
    out["curves"] = defer_list_or_build(deferred, sing.curve_count(), [&sing](JsonWriter& w, std::size_t c) {
      write_curve(w, sing, CurveId(static_cast<std::uint32_t>(c)));
    });
  }
  return out;
}

namespace {

// The per-entity lists of the base complex, written straight to the stream (keys in order).
void write_component(JsonWriter& w, const BaseComplex& bc, ComponentId c) {
  const ComponentInfo& info = bc.component(c);
  w.begin_object();
  w.key("block_corners");
  w.value(info.block_corners);
  w.key("corners");
  w.value(info.corners);
  w.key("direction_links");
  w.begin_array();
  for (std::uint32_t d = 0; d < info.directions && d < 3; ++d) w.array(bc.component_direction_links(c, d));
  w.end_array();
  w.key("directions");
  w.value(info.directions);
  w.key("hex_count");
  w.value(bc.component_hexes(c).size());
  w.key("hexes");
  w.array(bc.component_hexes(c));
  w.key("id");
  w.value(c.value);
  w.key("identified_corners");
  w.array(bc.identified_corners(c));
  w.key("identified_links");
  w.array(bc.identified_links(c));
  w.key("identified_patches");
  w.array(bc.identified_patches(c));
  w.key("kind");
  w.value(component_kind_name(info.kind));
  w.key("links");
  w.array(bc.component_links(c));
  w.key("loop_links");
  w.array(bc.loop_links(c));
  w.key("patches");
  w.array(bc.component_patches(c));
  if (!info.reason.empty()) {
    w.key("reason");
    w.value(std::string_view(info.reason));
  }
  w.key("self_touching");
  w.value(info.self_touching);
  w.key("touches_itself");
  w.value(info.touches_itself);
  w.end_object();
}

void write_patch(JsonWriter& w, const Topology& topo, const BaseComplex& bc, PatchId p) {
  w.begin_object();
  w.key("components");
  w.begin_array();
  for (ComponentId s : bc.patch_components(p)) {
    if (s.value == BaseComplex::kBoundarySide) {
      w.value("boundary");
    } else {
      w.value(s.value);
    }
  }
  w.end_array();
  w.key("face_count");
  w.value(bc.patch_faces(p).size());
  w.key("faces");
  w.array(bc.patch_faces(p));
  w.key("id");
  w.value(p.value);
  w.key("links");
  w.array(bc.patch_links(p));
  w.key("quads");
  w.begin_array();
  for (FaceId f : bc.patch_faces(p)) {
    w.array(topo.face_vertices(f));
  }
  w.end_array();
  w.end_object();
}

void write_link(JsonWriter& w, const Topology& topo, const BaseComplex& bc, LinkId l) {
  const Link& k = bc.link(l);
  w.begin_object();
  w.key("closed");
  w.value(k.closed);
  w.key("edge_count");
  w.value(bc.link_edges(l).size());
  w.key("edges");
  w.begin_array();
  for (EdgeId e : bc.link_edges(l)) {
    const auto v = topo.edge_vertices(e);
    w.begin_array();
    w.value(v[0].value);
    w.value(v[1].value);
    w.end_array();
  }
  w.end_array();
  write_ends(w, k.closed, k.front, k.back);
  w.key("id");
  w.value(l.value);
  w.end_object();
}

}  // namespace

nlohmann::json base_complex_json(const Topology& topo, const BaseComplex& bc, bool lists, DeferredJson* deferred) {
  std::size_t cubes = 0, rings = 0, others = 0, self_touching = 0;
  for (ComponentId c : bc.components()) {
    const ComponentInfo& info = bc.component(c);
    self_touching += info.self_touching;
    cubes += info.kind == ComponentKind::kCube;
    rings += info.kind == ComponentKind::kRing;
    others += info.kind == ComponentKind::kOther;
  }
  std::size_t smallest = 0, largest = 0;
  for (ComponentId c : bc.components()) {
    const std::size_t n = bc.component_hexes(c).size();
    smallest = c.value == 0 ? n : std::min(smallest, n);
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
                        {"component_size", {{"min", smallest}, {"max", largest}}},
                        {"self_touching_components", self_touching}};
  if (lists) {
    // The writers run when the report is written: topo and bc must outlive `deferred`.
    out["corner_list"] = ids(bc.corners());
    out["component_list"] = defer_list_or_build(deferred, bc.component_count(), [&bc](JsonWriter& w, std::size_t c) {
      write_component(w, bc, ComponentId(static_cast<std::uint32_t>(c)));
    });
    out["patch_list"] = defer_list_or_build(deferred, bc.patch_count(), [&topo, &bc](JsonWriter& w, std::size_t p) {
      write_patch(w, topo, bc, PatchId(static_cast<std::uint32_t>(p)));
    });
    out["link_list"] = defer_list_or_build(deferred, bc.link_count(), [&topo, &bc](JsonWriter& w, std::size_t l) {
      write_link(w, topo, bc, LinkId(static_cast<std::uint32_t>(l)));
    });
  }
  return out;
}

namespace {

// The singularity graph and the base complex must have been built from `topo`: the one has an
// entry per mesh edge and vertex, the other's components hold every hex once.
void require_built_on(const Topology& topo, const SingularityGraph& sing, const BaseComplex& bc, const char* what) {
  std::size_t hexes = 0;
  for (ComponentId c : bc.components()) hexes += bc.component_hexes(c).size();
  if (sing.edge_count() != topo.edge_count() || sing.vertex_count() != topo.vertex_count())
    throw UsageError(std::string(what) + ": the singularity graph was built on another topology (" +
                     std::to_string(sing.edge_count()) + " edges, this one has " + std::to_string(topo.edge_count()) +
                     ")");
  if (hexes != topo.hex_count())
    throw UsageError(std::string(what) + ": the base complex was built on another topology (" +
                     std::to_string(hexes) + " hexes, this one has " + std::to_string(topo.hex_count()) + ")");
}

}  // namespace

std::string structure_summary(const Topology& topo, const SingularityGraph& sing, const BaseComplex& bc) {
  require_built_on(topo, sing, bc, "structure_summary");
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
  for (CurveId c : sing.curves()) closed += sing.curve(c).closed;
  out << "\nsingular vertices: " << sing.singular_vertices().size() << "\nsingular curves: " << sing.curve_count()
      << " (" << sing.curve_count() - closed << " open, " << closed << " closed)\n";
  std::size_t smallest = 0, largest = 0, others = 0, self_touching = 0;
  for (ComponentId c : bc.components()) {
    const std::size_t n = bc.component_hexes(c).size();
    smallest = c.value == 0 ? n : std::min(smallest, n);
    largest = std::max(largest, n);
    others += bc.component(c).kind == ComponentKind::kOther;
    self_touching += bc.component(c).self_touching;
  }
  out << "base complex: V_B " << bc.corner_count() << ", E_B " << bc.link_count() << ", F_B " << bc.patch_count()
      << ", H_B " << bc.component_count() << " (component sizes " << smallest << ".." << largest << " hexes)\n";
  if (others > 0) {
    out << "components neither cube-like nor ring-like: " << others << " (see base_complex.component_list[].reason)\n";
  }
  if (self_touching > 0) {
    out << "self-touching components (glued to themselves along a corner, link or patch): " << self_touching
        << " (see base_complex.component_list[].reason)\n";
  }
  return out.str();
}

}  // namespace hexproof
