// find_seams and its sentence (reference/mesh/seams.h) on meshes whose seams are counted by hand,
// and the refusal of the pipeline that now names them.
#include <gtest/gtest.h>

#include "generators/grid.h"
#include "generators/polycube.h"
#include "generators/slit.h"
#include "reference/analysis/analysis.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/seams.h"
#include "reference/mesh/star_pieces.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using Edge = std::array<std::uint32_t, 2>;

TEST(Seams, ManifoldMeshesHaveNone) {
  EXPECT_TRUE(find_seams(make_grid(3, 2, 2)).empty());
  EXPECT_TRUE(find_seams(testing::hex_ring(5)).empty());
  EXPECT_TRUE(find_seams(make_polycube({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 2)).empty());
  EXPECT_EQ(describe_seams(find_seams(make_grid(2, 2, 2))), "");
}

// A hex naming a vertex the mesh does not have is refused as Topology::build refuses it, before
// any array is indexed with it (find_seams and unglue start here).
TEST(Seams, StarPiecesRefuseAMissingVertex) {
  HexMesh m = make_grid(1, 1, 1);
  m.hex_vertices[5] = 8;  // the grid has vertices 0..7
  try {
    detail::star_pieces(m);
    ADD_FAILURE() << "no error";
  } catch (const InvalidMeshError& e) {
    EXPECT_NE(std::string(e.what()).find("hex 0 references vertex 8"), std::string::npos) << e.what();
  }
  EXPECT_THROW(find_seams(m), InvalidMeshError);
}

TEST(Seams, StarPiecesOfAGridAreOnePerVertex) {
  const HexMesh g = make_grid(2, 2, 1);
  const detail::StarPieces s = detail::star_pieces(g);
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) EXPECT_EQ(s.piece_count[v], 1u) << v;
  EXPECT_EQ(s.corners.total(), 8 * g.hex_count());
  // The centre vertex (1,1,0) of the 2x2x1 grid is a corner of all four hexes.
  EXPECT_EQ(s.corners[1 + 3 * 1].size(), 4u);
}

TEST(Seams, CubesSharingAnEdge) {
  // Cube 0's edge {2,6} is cube 1's edge {0,4}: one edge in two hexes with no face between them,
  // and both its ends have two fans (one per cube).
  const SeamReport s = find_seams(testing::cubes_sharing_edge());
  EXPECT_EQ(s.edges, (std::vector<Edge>{{2, 6}}));
  EXPECT_EQ(s.vertices, (std::vector<std::uint32_t>{2, 6}));
  EXPECT_EQ(s.vertex_fans, (std::vector<std::uint32_t>{2, 2}));
  EXPECT_EQ(describe_seams(s),
            "1 edge where hexes meet only along the edge (2-6); 2 vertices whose hexes form 2 separate fans (2, 6); "
            "re-run with --unglue to split them");
}

TEST(Seams, CubesSharingAVertexHaveAPinchButNoSeamEdge) {
  const SeamReport s = find_seams(testing::cubes_sharing_vertex());
  EXPECT_TRUE(s.edges.empty());
  EXPECT_EQ(s.vertices, (std::vector<std::uint32_t>{6}));
  EXPECT_EQ(describe_seams(s), "1 vertex whose hexes form 2 separate fans (6); re-run with --unglue to split them");
}

TEST(Seams, ExamplesAreCutAfterTheLimit) {
  // The slit grid's mouth (plane x = 2, y = 0) has nz = 4 edges and 5 vertices.
  const SeamReport s = find_seams(make_slit_grid(3, 3, 4, 2, 2));
  ASSERT_EQ(s.edges.size(), 4u);
  ASSERT_EQ(s.vertices.size(), 5u);
  const std::string text = describe_seams(s, 2);
  EXPECT_NE(text.find("4 edges where hexes meet only along the edge ("), std::string::npos) << text;
  EXPECT_NE(text.find(", ...); 5 vertices whose hexes form 2 separate fans ("), std::string::npos) << text;
}

TEST(Seams, PolycubeBlocksGluedAlongAnEdge) {
  // Voxels (0,0,0) and (1,1,0), subdivided 3 times, touch along the lattice line x = y = 1:
  // 3 mesh edges and their 4 vertices, all on that line.
  const HexMesh m = make_polycube({{0, 0, 0}, {1, 1, 0}}, 3);
  const SeamReport s = find_seams(m);
  ASSERT_EQ(s.edges.size(), 3u);
  ASSERT_EQ(s.vertices.size(), 4u);
  const double x_line = m.point(VertexId(s.vertices[0])).x, y_line = m.point(VertexId(s.vertices[0])).y;
  for (auto v : s.vertices) {
    EXPECT_EQ(m.point(VertexId(v)).x, x_line);
    EXPECT_EQ(m.point(VertexId(v)).y, y_line);
  }
  for (const Edge& e : s.edges) {
    EXPECT_LT(e[0], e[1]);
    EXPECT_TRUE(std::binary_search(s.vertices.begin(), s.vertices.end(), e[0]));
    EXPECT_TRUE(std::binary_search(s.vertices.begin(), s.vertices.end(), e[1]));
  }
}

TEST(Seams, SlitGridMouth) {
  // Slit at x = 2 over 0 <= y <= 3 in a 4 x 5 x 2 grid: the mouth line (2, 0, z) has 3 vertices
  // and 2 edges; the tip (2, 3, z) is an ordinary crack front and is not a seam.
  const SeamReport s = find_seams(make_slit_grid(4, 5, 2, 2, 3));
  auto id = [](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return i + 5 * (j + 6 * k); };
  EXPECT_EQ(s.vertices, (std::vector<std::uint32_t>{id(2, 0, 0), id(2, 0, 1), id(2, 0, 2)}));
  EXPECT_EQ(s.edges, (std::vector<Edge>{{id(2, 0, 0), id(2, 0, 1)}, {id(2, 0, 1), id(2, 0, 2)}}));
}

TEST(Seams, TheRefusalNamesTheSeam) {
  AnalysisOptions o;
  o.last_stage = AnalysisStage::kStructure;
  const Analysis a = analyze(testing::cubes_sharing_edge(), o);
  ASSERT_FALSE(a.analysed());
  EXPECT_EQ(a.refusal(),
            "unstitched seam: 1 edge where hexes meet only along the edge (2-6); 2 vertices whose hexes form 2 "
            "separate fans (2, 6); re-run with --unglue to split them");
  // A pinch at one vertex alone does not stop the analysis (no edge is non-manifold).
  EXPECT_TRUE(analyze(testing::cubes_sharing_vertex(), o).analysed());
}

}  // namespace
}  // namespace hexproof
