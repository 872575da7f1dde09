// BoundarySurface and the boundary Euler characteristics against a plain transcription of the
// definitions read from every edge's fan (how they were computed before), on hand-built defects
// and on random grids with hexes removed and vertices identified (pinches, non-manifold edges,
// repeated vertices).
#include "validators/boundary_surface.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "generators/grid.h"
#include "reference/common/union_find.h"
#include "support/test_meshes.h"
#include "validators/damaged_grid.h"
#include "validators/boundary_checks.h"
#include "validators/vertex_star.h"

namespace hexproof::validators {
namespace {

using u32 = std::uint32_t;

// The distinct boundary faces in e's fan, increasing.
std::vector<u32> fan_boundary_faces(const Topology& t, EdgeId e) {
  std::set<u32> out;
  for (FanSlot s : t.edge_fan(e)) {
    for (FaceId f : {t.fan_face_before(s), t.fan_face_after(s)}) {
      if (t.face_on_boundary(f)) out.insert(f.value);
    }
  }
  return {out.begin(), out.end()};
}

// V - E + F per component of boundary faces glued at shared edges, components in order of
// their smallest face; vertices found through each boundary vertex's hex corners.
std::vector<std::int64_t> euler_from_fans(const HexMesh& m, const Topology& t) {
  std::map<u32, u32> index;  // boundary face -> 0..nb-1
  for (FaceId f : t.faces()) {
    if (t.face_on_boundary(f)) index.emplace(f.value, static_cast<u32>(index.size()));
  }
  detail::UnionFind uf(index.size());
  for (EdgeId e : t.edges()) {
    const std::vector<u32> faces = fan_boundary_faces(t, e);
    for (std::size_t i = 1; i < faces.size(); ++i) uf.unite(index.at(faces[0]), index.at(faces[i]));
  }
  std::map<u32, std::size_t> number;  // root -> component
  std::vector<std::int64_t> chi;
  auto component = [&](u32 face) { return number.at(uf.find(index.at(face))); };
  for (const auto& [face, i] : index) {
    if (number.emplace(uf.find(i), chi.size()).second) chi.push_back(0);
    chi[component(face)] += 1;
  }
  for (EdgeId e : t.edges()) {
    const std::vector<u32> faces = fan_boundary_faces(t, e);
    if (!faces.empty()) chi[component(faces[0])] -= 1;
  }
  for (VertexId v : t.vertices()) {
    std::set<std::size_t> components;
    for (u32 h : t.vertex_hexes(v)) {
      for (int c = 0; c < 8; ++c) {
        if (m.hex(HexId(h))[c] != v.value) continue;
        for (int k = 0; k < 3; ++k) {
          const FaceId f = t.hex_face(HexId(h), corner_tables().faces[c][k]);
          if (t.face_on_boundary(f)) components.insert(component(f.value));
        }
      }
    }
    for (std::size_t c : components) chi[c] += 1;
  }
  return chi;
}

// The first difference between the surface and the fans of m's edges, or "" when none.
std::string difference_from_fans(const HexMesh& m) {
  const Topology t = Topology::build(m);
  const BoundarySurface s(t);
  if (s.faces().size() != t.boundary_face_count()) return "boundary face count";
  if (!std::is_sorted(s.faces().begin(), s.faces().end())) return "faces not sorted";
  std::map<u32, std::vector<u32>> runs;
  for (std::size_t r = 0; r < s.run_count(); ++r) {
    std::vector<u32>& faces = runs[s.run_edge(r).value];
    if (!faces.empty()) return "two runs for edge " + std::to_string(s.run_edge(r).value);
    for (std::size_t k = 0; k < s.run_size(r); ++k) faces.push_back(s.faces()[s.run_face(r, k)]);
  }
  for (EdgeId e : t.edges()) {
    const auto it = runs.find(e.value);
    if ((it == runs.end() ? std::vector<u32>{} : it->second) != fan_boundary_faces(t, e))
      return "faces of edge " + std::to_string(e.value);
  }
  if (boundary_euler_characteristics(t, s) != euler_from_fans(m, t)) return "Euler characteristics";
  return "";
}

TEST(BoundarySurface, AgreesWithTheFansOnHandBuiltMeshes) {
  EXPECT_EQ(difference_from_fans(generators::make_grid(3, 2, 2)), "");
  EXPECT_EQ(difference_from_fans(testing::hex_ring(5)), "");
  EXPECT_EQ(difference_from_fans(testing::single_hex()), "");
  EXPECT_EQ(difference_from_fans(testing::doublet()), "");
  EXPECT_EQ(difference_from_fans(testing::cubes_sharing_vertex()), "");
  EXPECT_EQ(difference_from_fans(testing::cubes_sharing_edge()), "");
  EXPECT_EQ(difference_from_fans(testing::three_hexes_on_one_face()), "");
  HexMesh pinched_hex = generators::make_grid(2, 1, 1);
  pinched_hex.hex_vertices[1] = pinched_hex.hex_vertices[0];  // hex 0 repeats a vertex
  EXPECT_EQ(difference_from_fans(pinched_hex), "");
  EXPECT_EQ(difference_from_fans(HexMesh{}), "");
}

TEST(BoundarySurface, TwoFacesPerEdgeOnAGrid) {
  const HexMesh m = generators::make_grid(2, 3, 4);
  const Topology t = Topology::build(m);
  const BoundarySurface s(t);
  // A box's surface: 2(2*3 + 3*4 + 2*4) quads, each edge in two of them.
  EXPECT_EQ(s.faces().size(), 52u);
  EXPECT_EQ(s.run_count(), 2u * 52);
  for (std::size_t r = 0; r < s.run_count(); ++r) EXPECT_EQ(s.run_size(r), 2u);
}

RC_GTEST_PROP(BoundarySurface, AgreesWithTheFansOnDamagedGrids, ()) {
  RC_ASSERT(difference_from_fans(testing::damaged_grid(/*repeats=*/true)).empty());
}

}  // namespace
}  // namespace hexproof::validators
