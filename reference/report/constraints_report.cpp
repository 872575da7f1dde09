#include "reference/report/constraints_report.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "reference/mesh/errors.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using nlohmann::json;

template <class T, class F>
json capped(const std::vector<T>& items, F each) {
  json a = json::array();
  for (std::size_t i = 0; i < items.size() && i < kConstraintListLimit; ++i) a.push_back(each(items[i]));
  return a;
}

json id_list(const std::vector<std::uint32_t>& v) {
  json a = json::array();
  for (std::uint32_t x : v) a.push_back(x);
  return a;
}

json edge_ends(const Topology& topo, EdgeId e) {
  const auto v = topo.edge_vertices(e);
  return json::array({v[0].value, v[1].value});
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The report must come from this topology: its per-edge feature flags and its near-doublet
// edges and hexes are ids of `topo`.
void require_report_of(const Topology& topo, const ConstraintReport& r) {
  const bool edges_match = r.features.is_feature_edge.size() == topo.edge_count();
  const bool doublets_inside = std::all_of(r.near_doublets.begin(), r.near_doublets.end(), [&](const NearDoublet& d) {
    return d.edge.value < topo.edge_count() && d.hex.value < topo.hex_count();
  });
  if (!edges_match || !doublets_inside)
    throw UsageError("constraints_to_json: the constraint report was measured on another topology (" +
                     std::to_string(r.features.is_feature_edge.size()) + " edges, this one has " +
                     std::to_string(topo.edge_count()) + ")");
}

// Which features there are and whether the boundary constraints hold.
void add_feature_counts(json& out, const ConstraintReport& r) {
  const BoundaryFeatures& ft = r.features;
  out["feature_source"] = ft.from_tags ? "tags" : "dihedral";
  out["angle_deg"] = ft.angle_deg;
  out["surfaces"] = ft.surface_count;
  out["curves"] = ft.curves.chains.size();
  out["vertices"] = ft.vertices.size();
  if (ft.from_tags) {
    out["tags"] = {{"edges_not_on_boundary", ft.tag_edges_not_on_boundary},
                   {"corners_not_on_boundary", ft.tag_corners_not_on_boundary},
                   {"dropped_by_reader", ft.tags_dropped_by_reader}};
  }
  out["boundary"] = {{"surfaces_satisfied", r.surfaces_satisfied()},
                     {"curves_satisfied", r.curves_satisfied()},
                     {"vertices_satisfied", r.vertices_satisfied()},
                     {"satisfied", r.boundary_satisfied()}};
}

// Surfaces captured by several sheets (always), and every surface (with `lists`).
void add_surfaces(json& out, const ConstraintReport& r, bool lists) {
  json multi = json::array(), surfaces = json::array();
  for (std::uint32_t s = 0; s < r.surfaces.size(); ++s) {
    const SurfaceCapture& c = r.surfaces[s];
    if (c.sheets.size() > 1) {
      json t = json::array();
      for (std::size_t i = 0; i < c.transition_hexes.size() && i < kConstraintListLimit; ++i) {
        t.push_back(c.transition_hexes[i].value);
      }
      multi.push_back({{"surface", s},
                       {"sheets", id_list(c.sheets)},
                       {"patches", c.patches},
                       {"transition_hex_count", c.transition_hexes.size()},
                       {"transition_hexes", t}});
    }
    if (lists) {
      surfaces.push_back({{"surface", s},
                          {"faces", c.faces},
                          {"sheets", id_list(c.sheets)},
                          {"patches", c.patches},
                          {"satisfied", c.satisfied()}});
    }
  }
  out["surfaces_multi_sheet"] = multi;
  out["surface_list"] = surfaces;
}

// Every feature curve and feature vertex (empty lists without `lists`).
void add_curves_and_vertices(json& out, const ConstraintReport& r, bool lists) {
  const BoundaryFeatures& ft = r.features;
  json curves = json::array();
  if (lists) {
    for (std::uint32_t c = 0; c < r.curves.size(); ++c) {
      const CurveCapture& k = r.curves[c];
      const EdgeChain& chain = ft.curves.chains[c];
      curves.push_back({{"curve", c},
                        {"closed", chain.closed},
                        {"edges", ft.curves.edges[c].size()},
                        {"ends", chain.closed ? json::array() : json::array({chain.front.value, chain.back.value})},
                        {"chords", id_list(k.chords)},
                        {"uncaptured_edges", k.uncaptured_edges},
                        {"consecutive", k.consecutive},
                        {"satisfied", k.satisfied()}});
    }
  }
  out["curve_list"] = curves;

  json vertices = json::array();
  if (lists) {
    for (std::size_t i = 0; i < r.vertices.size(); ++i) {
      const VertexCapture& v = r.vertices[i];
      vertices.push_back({{"vertex", ft.vertices[i].value},
                          {"curves", v.curves},
                          {"centroids", v.centroids},
                          {"sheet_triples", v.sheet_triples},
                          {"needed", v.needed},
                          {"node", v.node},
                          {"satisfied", v.satisfied()}});
    }
  }
  out["vertex_list"] = vertices;
}

// Writers of a sheet's quality entry, keys in sorted order (the order nlohmann's DOM would use).
void write_stats(JsonWriter& w, const Stats& s) {
  w.begin_object();
  w.key("count");
  w.value(s.count);
  if (s.count == 0) {
    for (JsonKey k : {JsonKey("max"), JsonKey("mean"), JsonKey("min")}) {
      w.key(k);
      w.value(nlohmann::json());
    }
  } else {
    w.key("max");
    w.value(s.max);
    w.key("mean");
    w.value(s.mean);
    w.key("min");
    w.value(s.min);
  }
  w.end_object();
}

void write_sheet_quality(JsonWriter& w, const SheetQuality& q, std::uint32_t s) {
  w.begin_object();
  w.key("curvature_deg");
  write_stats(w, q.curvature);
  w.key("density");
  write_stats(w, q.density);
  w.key("edges");
  w.value(q.edges);
  w.key("hexes");
  w.value(q.hexes);
  w.key("keystone");
  write_stats(w, q.keystone);
  w.key("orthogonality_deg");
  write_stats(w, q.orthogonality);
  w.key("regular_edges");
  w.value(q.regular_edges);
  w.key("regularity");
  w.value(q.regularity());
  w.key("sheet");
  w.value(s);
  w.key("slots");
  w.value(q.slots);
  w.end_object();
}

// Per-sheet quality (a list written when the walk reaches it, in parallel chunks: one entry
// per sheet, a few hundred KB on an octree mesh) and the worst sheets of each measure.
void add_sheet_quality(json& out, const ConstraintReport& r, DeferredJson* deferred) {
  out["sheets"] = defer_list_or_build(deferred, r.sheets.size(), [&r](JsonWriter& w, std::size_t s) {
    write_sheet_quality(w, r.sheets[s], static_cast<std::uint32_t>(s));
  });
  constexpr std::size_t kWorst = 5;
  out["worst_sheets"] = {{"orthogonality", worst_sheets(r, SheetMeasure::kOrthogonality, kWorst)},
                         {"curvature", worst_sheets(r, SheetMeasure::kCurvature, kWorst)},
                         {"keystone", worst_sheets(r, SheetMeasure::kKeystone, kWorst)},
                         {"density", worst_sheets(r, SheetMeasure::kDensity, kWorst)},
                         {"regularity", worst_sheets(r, SheetMeasure::kRegularity, kWorst)}};
}

// Doublets and near-doublets: counts always, the capped lists with `lists`.
void add_doublets(json& out, const Topology& topo, const ConstraintReport& r, bool lists) {
  json doublets = {{"hex_pairs", r.hex_doublets.size()}, {"boundary_face_pairs", r.face_doublets.size()}};
  doublets["hex_list"] =
      lists ? capped(r.hex_doublets,
                     [](const HexDoublet& d) {
                       return json{{"hexes", {d.hexes[0].value, d.hexes[1].value}}, {"shared_faces", d.shared_faces}};
                     })
            : json::array();
  doublets["face_list"] =
      lists ? capped(r.face_doublets,
                     [](const FaceDoublet& d) {
                       return json{{"faces", {d.faces[0].value, d.faces[1].value}}, {"vertex", d.vertex.value}};
                     })
            : json::array();
  out["doublets"] = doublets;
  json near = {{"threshold_deg", r.near_doublet_deg}, {"count", r.near_doublets.size()}};
  near["list"] = lists ? capped(r.near_doublets,
                                [&](const NearDoublet& d) {
                                  return json{{"hex", d.hex.value},
                                              {"edge", edge_ends(topo, d.edge)},
                                              {"interior_deg", d.interior_deg}};
                                })
                       : json::array();
  out["near_doublets"] = near;
}

}  // namespace

json constraints_to_json(const Topology& topo, const ConstraintReport& r, bool lists, DeferredJson* deferred) {
  require_report_of(topo, r);
  json out;
  add_feature_counts(out, r);
  add_surfaces(out, r, lists);
  add_curves_and_vertices(out, r, lists);
  add_sheet_quality(out, r, deferred);
  add_doublets(out, topo, r, lists);
  return out;
}

std::string constraints_summary(const ConstraintReport& r) {
  const BoundaryFeatures& ft = r.features;
  std::string s = "features: ";
  s += std::to_string(ft.surface_count);
  s += " surfaces, ";
  s += std::to_string(ft.curves.chains.size());
  s += " curves, ";
  s += std::to_string(ft.vertices.size());
  s += " vertices (";
  if (ft.from_tags) {
    s += "from tags";
  } else {
    s += "normal angle > ";
    s += fmt(ft.angle_deg);
    s += " deg";
  }
  s += ")\n";
  s += "boundary constraints: surfaces ";
  s += std::to_string(r.surfaces_satisfied());
  s += "/";
  s += std::to_string(r.surfaces.size());
  s += " captured by one sheet (";
  s += std::to_string(r.surfaces_multi_sheet());
  s += " by several), curves ";
  s += std::to_string(r.curves_satisfied());
  s += "/";
  s += std::to_string(r.curves.size());
  s += ", vertices ";
  s += std::to_string(r.vertices_satisfied());
  s += "/";
  s += std::to_string(r.vertices.size());
  s += "\n";
  double orth = 90, curv = 0, key = 1, dens = 1, reg = 1;
  for (const SheetQuality& q : r.sheets) {
    if (q.orthogonality.count) orth = std::min(orth, q.orthogonality.min);
    if (q.curvature.count) curv = std::max(curv, q.curvature.max);
    if (q.keystone.count) key = std::min(key, q.keystone.min);
    if (q.density.count) dens = std::min(dens, q.density.min);
    if (q.edges) reg = std::min(reg, q.regularity());
  }
  s += "sheet quality (worst over ";
  s += std::to_string(r.sheets.size());
  s += " sheets): orthogonality ";
  s += fmt(orth);
  s += " deg, curvature ";
  s += fmt(curv);
  s += " deg, keystone ";
  s += fmt(key);
  s += ", density ";
  s += fmt(dens);
  s += ", regularity ";
  s += fmt(reg);
  s += "\n";
  s += "doublets: ";
  s += std::to_string(r.hex_doublets.size());
  s += " hex pairs, ";
  s += std::to_string(r.face_doublets.size());
  s += " boundary quad pairs; near-doublets: ";
  s += std::to_string(r.near_doublets.size());
  s += "\n";
  return s;
}

}  // namespace hexproof
