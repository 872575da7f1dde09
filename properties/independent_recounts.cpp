#include "properties/independent_recounts.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <optional>
#include <vector>

namespace hexproof::properties {
namespace {

std::string str(std::size_t x) { return std::to_string(x); }

// Root of x in a plain parent array (path halving); kept local so the recount shares no code
// with the stage it checks.
std::uint32_t root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Groups of `shared` (increasing component ids) joined through patches whose two sides are
// both in the set.
std::uint32_t patch_connected_groups(const BaseComplex& bc, const std::vector<std::uint32_t>& shared) {
  std::vector<std::uint32_t> parent(shared.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto index_of = [&](std::uint32_t c) -> std::ptrdiff_t {
    const auto it = std::lower_bound(shared.begin(), shared.end(), c);
    return it != shared.end() && *it == c ? it - shared.begin() : -1;
  };
  for (std::size_t i = 0; i < shared.size(); ++i) {
    for (PatchId p : bc.component_patches(ComponentId(shared[i]))) {
      const auto sides = bc.patch_components(p);
      const std::uint32_t other = sides[0].value == shared[i] ? sides[1].value : sides[0].value;
      if (other == BaseComplex::kBoundarySide || other == shared[i]) continue;
      const std::ptrdiff_t j = index_of(other);
      if (j >= 0) parent[root(parent, static_cast<std::uint32_t>(i))] = root(parent, static_cast<std::uint32_t>(j));
    }
  }
  std::uint32_t groups = 0;
  for (std::uint32_t i = 0; i < shared.size(); ++i) groups += root(parent, i) == i;
  return groups;
}

}  // namespace

std::string relation_counts_recounted(const BaseComplex& bc, const SheetDecomposition& d) {
  const auto& comps = d.sheet_components();
  for (const SheetDecomposition::Relation& rel : d.relations().list()) {
    std::vector<std::uint32_t> shared;
    const auto a = comps[rel.a.value], b = comps[rel.b.value];
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(shared));
    const std::string pair = "sheets " + str(rel.a.value) + " and " + str(rel.b.value);
    if (shared.size() != rel.shared_cells)
      return pair + " share " + str(shared.size()) + " components, the relation says " + str(rel.shared_cells);
    const std::uint32_t groups = patch_connected_groups(bc, shared);
    if (groups != rel.groups) return pair + ": I recounted is " + str(groups) + ", the relation says " + str(rel.groups);
  }
  return {};
}

std::string open_curves_end_at_singular_vertices(const SingularityGraph& sing) {
  for (CurveId c : sing.curves()) {
    const SingularCurve& curve = sing.curve(c);
    if (curve.closed) continue;
    for (const VertexId v : {curve.front, curve.back}) {
      if (!sing.vertex_singular(v))
        return "open curve " + str(c.value) + " ends at vertex " + str(v.value) + ", which is not singular";
    }
  }
  return {};
}

std::string irregular_edges_surrounded_by_complex_faces(const Topology& topo, const SingularityGraph& sing,
                                                        const BaseComplex& bc) {
  for (const EdgeId e : sing.irregular_edges()) {
    if (!bc.edge_in_complex(e)) return "irregular edge " + str(e.value) + " is not a complex edge";
    for (const FanSlot s : topo.edge_fan(e)) {
      for (const FaceId f : {topo.fan_face_before(s), topo.fan_face_after(s)}) {
        if (!bc.face_in_complex(f))
          return "face " + str(f.value) + " around irregular edge " + str(e.value) + " is inside component " +
                 str(bc.component_of_hex(s.hex()).value);
      }
    }
  }
  return {};
}

namespace {

// The first face around `a` that also holds both ends of `b`, or none.
std::optional<FaceId> face_with_both(const Topology& topo, EdgeId a, EdgeId b) {
  const auto bv = topo.edge_vertices(b);
  for (const FanSlot s : topo.edge_fan(a)) {
    for (const FaceId f : {topo.fan_face_before(s), topo.fan_face_after(s)}) {
      const auto fv = topo.face_vertices(f);
      if (std::find(fv.begin(), fv.end(), bv[0]) != fv.end() && std::find(fv.begin(), fv.end(), bv[1]) != fv.end())
        return f;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string corners_need_no_bend_rule(const Topology& topo, const SingularityGraph& sing, const BaseComplex& bc) {
  const std::uint32_t none = 0xFFFFFFFFu;
  std::vector<std::uint32_t> count(topo.vertex_count(), 0);
  std::vector<std::array<std::uint32_t, 2>> first_two(topo.vertex_count(), {none, none});
  for (EdgeId e : topo.edges()) {
    if (!bc.edge_in_complex(e)) continue;
    for (const FanSlot s : topo.edge_fan(e)) {
      for (const FaceId f : {topo.fan_face_before(s), topo.fan_face_after(s)}) {
        if (!bc.face_in_complex(f))
          return "face " + str(f.value) + " around complex edge " + str(e.value) + " is not a complex face";
      }
    }
    for (const VertexId v : topo.edge_vertices(e)) {
      if (count[v.value] < 2) first_two[v.value][count[v.value]] = e.value;
      ++count[v.value];
    }
  }
  for (VertexId v : topo.vertices()) {
    const bool by_count = sing.vertex_singular(v) || (count[v.value] != 0 && count[v.value] != 2);
    if (by_count != bc.vertex_is_corner(v))
      return "vertex " + str(v.value) + " (" + str(count[v.value]) + " complex edges, " +
             (sing.vertex_singular(v) ? "singular" : "not singular") + ") is " +
             (bc.vertex_is_corner(v) ? "" : "not ") + "a corner";
    if (count[v.value] != 2) continue;
    const EdgeId a(first_two[v.value][0]), b(first_two[v.value][1]);
    if (const auto f = face_with_both(topo, a, b))
      return "complex edges " + str(a.value) + " and " + str(b.value) + " bend at vertex " + str(v.value) + " in face " +
             str(f->value) + " with no third complex edge";
  }
  return {};
}

}  // namespace hexproof::properties
