// Session 11's shortcuts in the fine dual and the base complex against the definitions they
// replace, recomputed here the long way (plain arrays and walks, no code shared with the
// stages): on hand-made meshes and, with RapidCheck, on random meshes from every generator.
// - FineDual: orientability from the sheets' own union-find (the old code had a second
//   parity union-find over every edge), boundary loops over the boundary edges alone, dual
//   edges counted from the slots and the boundary faces (the old code visited every face).
// - BaseComplex: complex edges from a count over the complex faces (the old code walked every
//   edge's fan), patches joined only at edges with two complex faces, directions numbered in
//   the union-find's own array (the old code walked each component's hexes with a second array)
//   and matched on the 4 edges of the shared face (the old code searched all 12).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "generators/grid.h"
#include "generators/relabel.h"
#include "generators/revolve.h"
#include "properties/mesh_analysis.h"
#include "properties/mesh_gen.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/reference_cell.h"

namespace hexproof {
namespace {

using u32 = std::uint32_t;

u32 root_of(std::vector<u32>& parent, u32 x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}
void join(std::vector<u32>& parent, u32 a, u32 b) {
  a = root_of(parent, a);
  b = root_of(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}
std::vector<u32> singletons(std::size_t n) {
  std::vector<u32> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<u32>(i);
  return p;
}

// The faces holding edge e, from its fan (each once on a manifold mesh).
std::vector<FaceId> faces_at(const Topology& topo, EdgeId e) {
  std::vector<FaceId> out;
  const auto fan = topo.edge_fan(e);
  if (!topo.edge_fan_closed(e)) out.push_back(topo.fan_face_before(fan.front()));
  for (FanSlot s : fan) out.push_back(topo.fan_face_after(s));
  return out;
}

// Orientability per sheet by a breadth-first 2-colouring of the edges: within each hex slot the
// four edges run the same way along the axis.
std::string orientability_rederived(const Topology& topo, const FineDual& dual) {
  struct Arc {
    u32 to;
    std::uint8_t flip;
  };
  std::vector<std::vector<Arc>> arcs(topo.edge_count());
  for (HexId h : topo.hexes()) {
    const auto v = topo.hex_vertices(h);
    auto up = [&](int le) -> std::uint8_t { return v[cell::kEdgeVertices[le][0]] < v[cell::kEdgeVertices[le][1]]; };
    for (int a = 0; a < 3; ++a) {
      for (int k = 1; k < 4; ++k) {
        const u32 e0 = topo.hex_edge(h, 4 * a).value, e = topo.hex_edge(h, 4 * a + k).value;
        const std::uint8_t flip = up(4 * a) ^ up(4 * a + k);
        arcs[e0].push_back({e, flip});
        arcs[e].push_back({e0, flip});
      }
    }
  }
  std::vector<std::uint8_t> colour(topo.edge_count(), 2);
  std::vector<bool> orientable(dual.sheet_count(), true);
  std::vector<u32> queue;
  for (u32 seed = 0; seed < topo.edge_count(); ++seed) {
    if (colour[seed] != 2) continue;
    colour[seed] = 0;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const u32 e = queue.back();
      queue.pop_back();
      for (const Arc& arc : arcs[e]) {
        const std::uint8_t want = colour[e] ^ arc.flip;
        if (colour[arc.to] == 2) {
          colour[arc.to] = want;
          queue.push_back(arc.to);
        } else if (colour[arc.to] != want) {
          orientable[dual.sheet_of_edge(EdgeId(e))] = false;
        }
      }
    }
  }
  for (u32 s = 0; s < dual.sheet_count(); ++s) {
    if (dual.sheet(s).orientable != orientable[s]) return "sheet " + std::to_string(s) + ": orientable differs";
  }
  return {};
}

// Boundary loops per sheet: classes of all edges joined across boundary faces (opposite sides),
// counted over the boundary edges; and the Euler characteristic from a count over every face.
std::string boundary_loops_rederived(const Topology& topo, const FineDual& dual) {
  std::vector<u32> parent = singletons(topo.edge_count());
  for (FaceId f : topo.faces()) {
    if (!topo.face_on_boundary(f)) continue;
    const auto e = topo.face_edges(f);
    join(parent, e[0].value, e[2].value);
    join(parent, e[1].value, e[3].value);
  }
  // Euler characteristic: V - E + F of the dual surface, E counted over every face (one dual
  // edge per pair of opposite sides).
  std::vector<std::int64_t> dual_edges(dual.sheet_count(), 0);
  for (FaceId f : topo.faces()) {
    const auto e = topo.face_edges(f);
    ++dual_edges[dual.sheet_of_edge(e[0])];
    ++dual_edges[dual.sheet_of_edge(e[1])];
  }
  for (u32 s = 0; s < dual.sheet_count(); ++s) {
    const std::int64_t euler = std::int64_t{dual.sheet(s).edge_count} - dual_edges[s] + dual.sheet(s).slot_count;
    if (dual.sheet(s).euler != euler) return "sheet " + std::to_string(s) + ": Euler characteristic differs";
  }
  std::vector<u32> loops(dual.sheet_count(), 0);
  std::vector<bool> seen(topo.edge_count(), false);
  for (EdgeId e : topo.edges()) {
    if (!topo.edge_on_boundary(e)) continue;
    const u32 r = root_of(parent, e.value);
    if (!seen[r]) {
      seen[r] = true;
      ++loops[dual.sheet_of_edge(e)];
    }
  }
  for (u32 s = 0; s < dual.sheet_count(); ++s) {
    if (dual.sheet(s).boundary_loops != loops[s]) return "sheet " + std::to_string(s) + ": boundary loops differ";
    if (dual.sheet(s).closed != (loops[s] == 0)) return "sheet " + std::to_string(s) + ": closed differs";
  }
  return {};
}

// Complex edges from each edge's fan, and patches as classes of complex faces joined around
// every edge outside the links.
std::string complex_edges_and_patches_rederived(const Topology& topo, const SingularityGraph& sing,
                                                const BaseComplex& bc) {
  std::vector<u32> parent = singletons(topo.face_count());
  for (EdgeId e : topo.edges()) {
    u32 n = 0, first = kNone;
    for (FaceId f : faces_at(topo, e)) {
      if (!bc.face_in_complex(f)) continue;
      ++n;
      if (first == kNone) {
        first = f.value;
      } else if (!bc.edge_in_complex(e)) {
        join(parent, first, f.value);
      }
    }
    const bool member = sing.edge_irregular(e) || (n != 0 && n != 2);
    if (bc.edge_in_complex(e) != member) return "edge " + std::to_string(e.value) + ": complex edge differs";
  }
  // Patches numbered by their smallest face.
  std::vector<u32> id_of_root(topo.face_count(), kNone);
  u32 next = 0;
  for (FaceId f : topo.faces()) {
    if (!bc.face_in_complex(f)) continue;
    const u32 r = root_of(parent, f.value);
    if (id_of_root[r] == kNone) id_of_root[r] = next++;
    if (bc.patch_of_face(f).value != id_of_root[r]) return "face " + std::to_string(f.value) + ": patch differs";
  }
  if (next != bc.patch_count()) return "patch count differs";
  return {};
}

// Directions: slots joined across faces inside a component, the match found among all 12 edges
// of the second hex, numbered by walking each component's hexes in order.
std::string directions_rederived(const Topology& topo, const BaseComplex& bc) {
  std::vector<u32> parent = singletons(3 * topo.hex_count());
  for (FaceId f : topo.faces()) {
    const auto hf = topo.face_halffaces(f);
    if (bc.face_in_complex(f) || hf.size() != 2) continue;
    const HexId h1 = hf[0].hex(), h2 = hf[1].hex();
    join(parent, 3 * h1.value + cell::face_axis(hf[0].local()), 3 * h2.value + cell::face_axis(hf[1].local()));
    for (int le1 = 0; le1 < 12; ++le1) {
      for (int le2 = 0; le2 < 12; ++le2) {
        if (topo.hex_edge(h1, le1) == topo.hex_edge(h2, le2))
          join(parent, 3 * h1.value + cell::edge_axis(le1), 3 * h2.value + cell::edge_axis(le2));
      }
    }
  }
  std::vector<u32> local(3 * topo.hex_count(), kNone);
  for (ComponentId c : bc.components()) {
    u32 next = 0;
    for (HexId h : bc.component_hexes(c)) {
      for (int a = 0; a < 3; ++a) {
        const u32 r = root_of(parent, 3 * h.value + a);
        if (local[r] == kNone) local[r] = next++;
        if (bc.hex_direction(h, a) != local[r])
          return "hex " + std::to_string(h.value) + " axis " + std::to_string(a) + ": direction differs";
      }
    }
    if (bc.component(c).directions != next) return "component " + std::to_string(c.value) + ": directions differ";
  }
  return {};
}

void expect_rederived(HexMesh mesh) {
  const auto a = properties::analyse_mesh(std::move(mesh));
  EXPECT_EQ(orientability_rederived(a->topo, a->dual), "");
  EXPECT_EQ(boundary_loops_rederived(a->topo, a->dual), "");
  EXPECT_EQ(complex_edges_and_patches_rederived(a->topo, a->sing, a->bc), "");
  EXPECT_EQ(directions_rederived(a->topo, a->bc), "");
}

TEST(StructureRederived, Grid) { expect_rederived(generators::make_grid(3, 2, 4)); }
TEST(StructureRederived, RelabelledGrid) { expect_rederived(generators::relabel(generators::make_grid(3, 3, 2), 7)); }
// Revolved squares: rings, sheets crossing themselves, Moebius sheets (half-turn sweeps).
TEST(StructureRederived, RevolvedSquares) {
  for (int turns = 0; turns < 4; ++turns) expect_rederived(generators::revolve_square(2, 8, turns));
}

RC_GTEST_PROP(StructureRederived, HoldsOnRandomMeshes, ()) {
  const auto recipe = *properties::mesh_recipes();
  std::unique_ptr<properties::MeshAnalysis> a;
  try {
    a = properties::analyse_mesh(properties::build_mesh(recipe));
  } catch (const InvalidMeshError&) {
    RC_DISCARD("structure not defined on this mesh");
  }
  for (const std::string& v :
       {orientability_rederived(a->topo, a->dual), boundary_loops_rederived(a->topo, a->dual),
        complex_edges_and_patches_rederived(a->topo, a->sing, a->bc), directions_rederived(a->topo, a->bc)}) {
    if (!v.empty()) RC_FAIL(v);
  }
}

}  // namespace
}  // namespace hexproof
