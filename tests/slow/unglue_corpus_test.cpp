// The four HexDom meshes of the shared corpus with an unstitched seam (label `slow`): refused
// without --unglue, naming the seam; analysed with it, splitting exactly the seam's vertices.
// Their counts against the released code are compared by tools/peer_compare.py (ctest
// peer_counts, differences explained in corpus/PEER_DIFFERENCES.tsv and docs/definitions.md).
#include <gtest/gtest.h>

#include <string>

#include "cli/exit_codes.h"
#include "cli/run_hexproof.h"
#include "cli/survey_support.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

struct SeamCase {
  const char* file;
  int seam_edges, split_vertices;  // as `hexproof validate` names them (see the seams line)
};

TEST(UnglueSlow, HexDomSeamMeshesAnalyseWithUnglue) {
  if (!testing::shared_corpus_present()) GTEST_SKIP() << "shared corpus absent (" << testing::shared_corpus() << ")";
  const SeamCase cases[] = {{"2022_Yu_HexDom/rockerarm3_hex.vtk", 8, 10},
                            {"2022_Yu_HexDom/mount2_hex.vtk", 64, 72},
                            {"2022_Yu_HexDom/fertility3_hex.vtk", 2, 2},
                            {"2022_Yu_HexDom/bunny_hex.vtk", 24, 28}};
  for (const SeamCase& c : cases) {
    const std::string path = (testing::shared_corpus() / c.file).string();
    const auto [refused, refused_code] = testing::analyze_report(path);
    ASSERT_FALSE(refused.is_discarded()) << c.file;
    EXPECT_EQ(refused_code, cli::kExitRefused) << c.file;
    EXPECT_EQ(refused["analysis"]["seams"]["edges"], c.seam_edges) << c.file;
    EXPECT_EQ(refused["analysis"]["seams"]["vertices"], c.split_vertices) << c.file;
    EXPECT_NE(refused["analysis"]["reason"].get<std::string>().find("re-run with --unglue"), std::string::npos);
    const auto [report, code] = testing::analyze_report(path, "--unglue");
    ASSERT_FALSE(report.is_discarded()) << c.file;
    EXPECT_EQ(report["analysis"]["done"], true) << c.file;
    EXPECT_EQ(report["unglued"]["split_vertices"], c.split_vertices) << c.file;
    EXPECT_EQ(report["unglued"]["new_vertices"], c.split_vertices) << c.file;  // two fans each
    EXPECT_EQ(report["mesh"]["vertices"].get<int>(), refused["mesh"]["vertices"].get<int>() + c.split_vertices);
    // Still invalid for its inverted hexes (exit 1), but no longer for its topology.
    EXPECT_EQ(code, cli::kExitInvalid) << c.file;
    for (const auto& check : report["checks"]) {
      if (check["name"] == "vertex_link_not_sphere_or_disk" || check["name"] == "boundary_edge_not_in_two_faces") {
        EXPECT_EQ(check["count"], 0) << c.file << " " << check["name"];
      }
    }
  }
}

}  // namespace
}  // namespace hexproof
