// The base complex's rows built per chunk of 4096 patches or components in parallel: on an
// octree mesh of several chunks, every list is its sequential definition and the same with one
// thread and two, and the sheets (side patches and relations, per chunk of 16 classes) too.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include <tbb/global_control.h>

#include "generators/octree.h"
#include "reference/base_complex/base_complex.h"
#include "reference/sheets/sheet_decomposition.h"
#include "support/analysis.h"

namespace hexproof {
namespace {

// A 24 x 24 x 6 box of cells, every third cell along each axis refined once: each refined
// cell and the transition templates round it make many small blocks.
HexMesh octree_of_many_components() {
  generators::OctreeBox box;
  box.cells = {24, 24, 6};
  return generators::octree_mesh(box, 1,
                                 [](const std::array<double, 3>& lo, const std::array<double, 3>&, std::uint32_t) {
                                   auto third = [](double x) { return static_cast<int>(x + 0.5) % 3 == 0; };
                                   return third(lo[0]) && third(lo[1]) && third(lo[2]);
                                 })
      .mesh;
}

template <class Span>
std::vector<std::uint32_t> raw(Span s) {
  std::vector<std::uint32_t> out;
  for (auto x : s) out.push_back(static_cast<std::uint32_t>(x.value));
  return out;
}

// Every list the chunked steps write, flattened.
struct Lists {
  std::vector<std::vector<std::uint32_t>> rows;
  std::vector<std::string> reasons;
  bool operator==(const Lists&) const = default;
};

Lists lists_of(const BaseComplex& bc, const SheetDecomposition& sheets) {
  Lists out;
  for (PatchId p : bc.patches()) out.rows.push_back(raw(bc.patch_links(p)));
  for (ComponentId c : bc.components()) {
    out.rows.push_back(raw(bc.component_links(c)));
    out.rows.push_back(raw(bc.component_patches(c)));
    for (std::uint32_t d = 0; d < 3; ++d) out.rows.push_back(raw(bc.component_direction_links(c, d)));
    out.rows.push_back(raw(bc.identified_links(c)));
    out.rows.push_back(raw(bc.identified_patches(c)));
    out.rows.push_back(raw(bc.loop_links(c)));
    std::vector<std::uint32_t> block;
    for (const BlockEdge& b : bc.block_edges(c)) block.insert(block.end(), {b.link, b.direction, b.faces[0], b.faces[1]});
    out.rows.push_back(block);
    const ComponentInfo& info = bc.component(c);
    out.reasons.push_back(std::string(component_kind_name(info.kind)) + " " + info.reason);
  }
  for (SheetId s : sheets.sheets().sheet_ids()) out.rows.push_back(raw(sheets.sheets().side_patches(s)));
  for (const auto& r : sheets.relations().list()) {
    out.rows.push_back({r.a.value, r.b.value, r.shared_cells, r.groups, r.shared_sides, static_cast<std::uint32_t>(r.kind)});
  }
  return out;
}

TEST(BaseComplexChunks, ListsAreTheirDefinitionsAndTheSameWithOneAndTwoThreads) {
  std::vector<Lists> runs;
  for (const int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    const testing::Analysis a = testing::analyse(octree_of_many_components());
    const BaseComplex& bc = a.bc;
    ASSERT_GT(bc.component_count(), 4096u) << a.mesh.hex_count() << " hexes";  // several chunks of components
    ASSERT_GT(bc.patch_count(), 2 * 4096u);
    // Patch links: the links of the patch's face edges, increasing, each once.
    for (PatchId p : bc.patches()) {
      std::vector<std::uint32_t> expected;
      for (FaceId f : bc.patch_faces(p)) {
        for (EdgeId e : a.topo.face_edges(f)) {
          if (bc.edge_in_complex(e)) expected.push_back(bc.link_of_edge(e).value);
        }
      }
      std::sort(expected.begin(), expected.end());
      expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
      ASSERT_EQ(raw(bc.patch_links(p)), expected) << "patch " << p.value;
    }
    // Component links: the union of its patches' links; block edges ordered by (link, slot).
    for (ComponentId c : bc.components()) {
      std::vector<std::uint32_t> expected;
      for (PatchId p : bc.component_patches(c)) {
        for (LinkId l : bc.patch_links(p)) expected.push_back(l.value);
      }
      std::sort(expected.begin(), expected.end());
      expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
      ASSERT_EQ(raw(bc.component_links(c)), expected) << "component " << c.value;
      const auto edges = bc.block_edges(c);
      ASSERT_TRUE(std::is_sorted(edges.begin(), edges.end(),
                                 [](const BlockEdge& x, const BlockEdge& y) { return x.link < y.link; }));
    }
    const SheetDecomposition sheets(bc, MetricProfile::kPaper);
    ASSERT_GT(sheets.sheets().sheet_count(), 16u);  // several chunks of classes
    runs.push_back(lists_of(bc, sheets));
  }
  EXPECT_TRUE(runs[0] == runs[1]);
}

}  // namespace
}  // namespace hexproof
