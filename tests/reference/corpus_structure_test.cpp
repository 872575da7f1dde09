// The structure properties on real meshes: every shipped corpus mesh, and every shared-corpus
// mesh when ../shared/corpus is present. Meshes the analysis refuses must be refused with a
// clear InvalidMeshError, never crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "properties/dual_surface_properties.h"
#include "properties/structure_properties.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/topology/analysable.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

std::vector<std::filesystem::path> meshes_in(const std::filesystem::path& dir) { return testing::corpus_meshes(dir); }

std::size_t cell_complexes = 0;  // meshes on which the Euler identity was checked

// Returns false when the mesh is refused as not analysable.
bool check_structure(const std::filesystem::path& path) {
  SCOPED_TRACE(path.string());
  const ReadResult r = read_mesh(path);
  const Topology topo = Topology::build(r.mesh);
  try {
    require_analysable(r.mesh, topo);
  } catch (const InvalidMeshError& e) {
    EXPECT_FALSE(topo.is_manifold() && std::string(e.what()).find("repeated") == std::string::npos) << e.what();
    return false;
  }
  const SingularityGraph sing = SingularityGraph::build(topo);
  const BaseComplex bc = BaseComplex::build(topo, sing);
  const FineDual dual = FineDual::build(topo);
  const SheetDecomposition d(bc, MetricProfile::kPaper);
  EXPECT_EQ(properties::components_partition_hexes(topo, bc), "");
  EXPECT_EQ(properties::patches_have_consistent_sides(topo, bc), "");
  EXPECT_EQ(properties::euler_identity_on_cell_complexes(topo, bc), "");
  cell_complexes += properties::base_complex_is_cell_complex(topo, bc);
  EXPECT_EQ(properties::singular_curves_are_uniform_chains(topo, sing), "");
  EXPECT_EQ(properties::chords_lie_on_their_two_sheets(topo, dual), "");
  EXPECT_EQ(properties::sheets_closed_or_reach_boundary(topo, dual), "");
  EXPECT_EQ(properties::main_sheets_cover_and_are_irredundant(bc, d), "");
  EXPECT_EQ(properties::matrix_symmetric_nonnegative(d), "");
  EXPECT_EQ(properties::main_off_diagonal_norm_bounded(d), "");
  for (const auto& a : analyse_dual_surfaces(r.mesh, topo, bc, d)) {
    EXPECT_EQ(properties::dual_faces_match_visits(d.sheets(), a->dual()), "");
    EXPECT_EQ(properties::dual_crossings_match_intersections(d.sheets(), a->dual()), "");
    EXPECT_EQ(properties::dual_boundary_matches_sheet(topo, bc, d.sheets(), a->dual()), "");
    EXPECT_EQ(properties::dual_euler_consistent(a->dual()), "");
    EXPECT_EQ(properties::quad_valences_match_euler(a->dual().surface), "");
    EXPECT_EQ(properties::chords_cover_quad_slots(*a), "");
  }
  return true;
}

TEST(CorpusStructure, ShippedMeshesSatisfyEveryProperty) {
  const auto meshes = meshes_in(testing::shipped_corpus());
  ASSERT_GE(meshes.size(), 10u);
  std::size_t analysed = 0;
  for (const auto& m : meshes) analysed += check_structure(m);
  // bunny_hex and fertility3_hex carry non-manifold edges (docs/definitions.md).
  EXPECT_EQ(analysed, meshes.size() - 2);
  EXPECT_GE(cell_complexes, 3u);  // the identity was really exercised
}

TEST(CorpusStructure, SharedMeshesSatisfyEveryProperty) {
  if (!testing::shared_corpus_present()) {
    GTEST_SKIP() << "shared corpus absent (" << testing::shared_corpus() << "): only the shipped corpus was checked";
  }
  std::size_t analysed = 0, refused = 0;
  for (const auto& m : meshes_in(testing::shared_corpus())) {
    (check_structure(m) ? analysed : refused) += 1;
  }
  EXPECT_EQ(refused, 4u);  // the four non-manifold HexDom meshes of corpus/PEER_DIFFERENCES.tsv
  EXPECT_GE(analysed, 55u);
}

}  // namespace
}  // namespace hexproof

namespace hexproof {
namespace {

// val3 / val5 (HexBox, [Xu18] Fig. 2): a block around one interior singular edge of valence
// 3 (5): the 3 (5) separation surfaces from it cut the block into 3 (5) components, one hex each.
TEST(CorpusStructure, Val3AndVal5HaveOneComponentPerHexAroundTheEdge) {
  for (std::uint32_t k : {3u, 5u}) {
    const ReadResult r =
        read_mesh(testing::shipped_corpus() / ("2023_Zoccheddu_HexBox/val" + std::to_string(k) + ".mesh"));
    const Topology topo = Topology::build(r.mesh);
    const SingularityGraph sing = SingularityGraph::build(topo);
    const BaseComplex bc = BaseComplex::build(topo, sing);
    std::size_t interior = 0;
    for (EdgeId e : sing.irregular_edges()) {
      if (!topo.edge_on_boundary(e)) {
        ++interior;
        EXPECT_EQ(topo.edge_valence(e), k);
      }
    }
    EXPECT_EQ(interior, 1u);
    EXPECT_EQ(bc.component_count(), k);
    for (ComponentId c : bc.components()) EXPECT_EQ(bc.component(c).kind, ComponentKind::kCube);
  }
}

}  // namespace
}  // namespace hexproof
