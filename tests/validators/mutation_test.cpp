// Mutation check of the validator: each corrupting mutation of a valid mesh must be caught by
// the check meant to find it (and the unmutated mesh passes everything).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "generators/grid.h"
#include "support/test_meshes.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

std::set<std::string> failing(const HexMesh& m) {
  const Topology t = Topology::build(m);
  const ValidationReport r = validate(m, t);
  std::set<std::string> out;
  for (const CheckResult& c : r.checks) {
    if (c.failed()) out.insert(c.name);
  }
  return out;
}

struct Mutation {
  const char* name;
  HexMesh (*apply)(HexMesh);
  const char* caught_by;
};

HexMesh flip_one_hex(HexMesh m) {  // mirror hex 4's numbering: it turns inside out
  std::swap(m.hex_vertices[8 * 4 + 0], m.hex_vertices[8 * 4 + 1]);
  std::swap(m.hex_vertices[8 * 4 + 3], m.hex_vertices[8 * 4 + 2]);
  std::swap(m.hex_vertices[8 * 4 + 4], m.hex_vertices[8 * 4 + 5]);
  std::swap(m.hex_vertices[8 * 4 + 7], m.hex_vertices[8 * 4 + 6]);
  return m;
}
HexMesh swap_two_vertices(HexMesh m) {  // corners 0 and 6 of hex 4 trade places: a tangled hex
  std::swap(m.hex_vertices[8 * 4 + 0], m.hex_vertices[8 * 4 + 6]);
  return m;
}
HexMesh duplicate_a_face(HexMesh m) {  // a third hex on the face between hexes 0 and 1
  const auto h = m.hex(HexId(0));
  // Hex 0's x+ face {1,2,6,5} gets a new hex beyond it, reusing the face's four vertices.
  const std::uint32_t f[4] = {h[1], h[2], h[6], h[5]};
  const std::uint32_t base = static_cast<std::uint32_t>(m.vertex_count());
  for (int k = 0; k < 4; ++k) {
    const Point3 p = m.point(VertexId(f[k]));
    m.add_vertex(p.x + 0.5, p.y, p.z + 3.0);
  }
  m.add_hex({f[0], base + 0, base + 1, f[1], f[3], base + 3, base + 2, f[2]});
  return m;
}
HexMesh glue_two_vertices(HexMesh m) {  // the two ends of an edge of hex 4 become one vertex
  const std::uint32_t a = m.hex_vertices[8 * 4 + 0], b = m.hex_vertices[8 * 4 + 1];
  for (auto& v : m.hex_vertices) {
    if (v == b) v = a;
  }
  return m;
}
HexMesh delete_a_hex(HexMesh m) {  // 2 x 2 x 1 grid minus two diagonal hexes: they touch along an edge
  HexMesh g = make_grid(2, 2, 1);
  g.hex_vertices.erase(g.hex_vertices.begin() + 8 * 2, g.hex_vertices.begin() + 8 * 3);  // hex (0,1)
  g.hex_vertices.erase(g.hex_vertices.begin() + 8 * 1, g.hex_vertices.begin() + 8 * 2);  // hex (1,0)
  (void)m;
  return g;
}
HexMesh make_a_doublet(HexMesh) { return testing::doublet(); }

TEST(Mutation, EveryMutationIsCaughtByItsCheck) {
  const HexMesh base = make_grid(3, 3, 1);
  ASSERT_TRUE(failing(base).empty());
  const Mutation mutations[] = {
      {"flip one hex", flip_one_hex, "inconsistent_orientation"},
      {"swap two vertices of a hex", swap_two_vertices, "inverted_hex"},
      {"duplicate a face", duplicate_a_face, "face_shared_by_more_than_two_hexes"},
      {"glue two vertices", glue_two_vertices, "hex_repeated_vertex"},
      {"delete a hex", delete_a_hex, "boundary_edge_not_in_two_faces"},
      {"make a doublet", make_a_doublet, "hex_doublet"},
  };
  for (const Mutation& mu : mutations) {
    const auto f = failing(mu.apply(base));
    EXPECT_TRUE(f.count(mu.caught_by)) << mu.name << " was not caught by " << mu.caught_by;
  }
}

}  // namespace
}  // namespace hexproof
