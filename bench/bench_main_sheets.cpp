// Main-sheet search at scale: relations + matrix + candidate covers + ranking on synthetic
// decompositions (each component lies on three random sheets, sheets of one direction are
// disjoint), and on the largest shared-corpus meshes when present.
//
//   bench_main_sheets [SHEETS ...]     (default 150 500 2000)
//
// Targets on the 2-core reference machine: under 0.1 s for 150 sheets, under 5 s for 2,000
// ([Xu18] Table 3 needed 112 s for 134 sheets).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "generators/random.h"
#include "reference/base_complex/base_complex.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/io/mesh_io.h"
#include "reference/main_sheets/main_selection.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/topology/topology.h"

using namespace hexproof::detail;

using namespace hexproof::generators;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A synthetic block structure: components on a 3D lattice of blocks; the sheet of direction d
// through block (i, j, k) is the layer of its coordinate d, cut into random runs so that the
// number of sheets reaches `target`.
void synthetic(std::uint32_t target) {
  using hexproof::detail::Csr;
  hexproof::generators::SplitMix64 rng(target);
  const std::uint32_t n = 12;  // 12^3 = 1728 components
  const std::uint32_t comps = n * n * n;
  std::vector<std::uint32_t> sheet_of(3 * comps);
  std::uint32_t sheets = 0;
  // Each layer of direction d is split into pieces along a random walk of cut points.
  const std::uint32_t per_direction = std::max<std::uint32_t>(1, target / 3);
  const std::uint32_t pieces = std::max<std::uint32_t>(1, per_direction / n);
  for (std::uint32_t d = 0; d < 3; ++d) {
    for (std::uint32_t layer = 0; layer < n; ++layer) {
      for (std::uint32_t c = 0; c < comps; ++c) {
        const std::uint32_t x[3] = {c % n, (c / n) % n, c / (n * n)};
        if (x[d] != layer) continue;
        const std::uint32_t along = x[(d + 1) % 3] * n + x[(d + 2) % 3];
        sheet_of[3 * c + d] = sheets + along * pieces / (n * n);
      }
      sheets += pieces;
    }
  }
  Csr<std::uint32_t> cells = Csr<std::uint32_t>::build(sheets, [&](auto emit) {
    for (std::uint32_t c = 0; c < comps; ++c) {
      for (std::uint32_t d = 0; d < 3; ++d) emit(sheet_of[3 * c + d], c);
    }
  });
  // Side patches: one id per (component, direction, side), shared by lattice neighbours.
  Csr<std::uint32_t> sides = Csr<std::uint32_t>::build(sheets, [&](auto emit) {
    for (std::uint32_t c = 0; c < comps; ++c) {
      const std::uint32_t x[3] = {c % n, (c / n) % n, c / (n * n)};
      for (std::uint32_t d = 0; d < 3; ++d) {
        emit(sheet_of[3 * c + d], 2 * (3 * c + d));
        if (x[d] + 1 < n) emit(sheet_of[3 * c + d], 2 * (3 * c + d) + 1);
      }
    }
  });
  for (std::uint32_t s = 0; s < sheets; ++s) {  // rows must be increasing and unique
    auto b = cells.items.begin() + cells.offsets[s], e = cells.items.begin() + cells.offsets[s + 1];
    std::sort(b, e);
    auto sb = sides.items.begin() + sides.offsets[s], se = sides.items.begin() + sides.offsets[s + 1];
    std::sort(sb, se);
  }
  Csr<std::uint32_t> neighbours = Csr<std::uint32_t>::build(comps, [&](auto emit) {
    for (std::uint32_t c = 0; c < comps; ++c) {
      const std::uint32_t x[3] = {c % n, (c / n) % n, c / (n * n)};
      const std::uint32_t stride[3] = {1, n, n * n};
      for (std::uint32_t d = 0; d < 3; ++d) {
        if (x[d] > 0) emit(c, c - stride[d]);
        if (x[d] + 1 < n) emit(c, c + stride[d]);
      }
    }
  });
  auto t0 = Clock::now();
  const hexproof::SheetRelations rel = hexproof::SheetRelations::build(cells, sides, neighbours);
  const double rel_s = seconds_since(t0);
  const hexproof::detail::Csr<std::uint32_t> no_side_cells;  // only the xu2018-code profile reads them
  const hexproof::SheetMatrix matrix(
      hexproof::MatrixInput<hexproof::SheetIds>{rel, cells, sides, no_side_cells, std::vector<std::uint32_t>(sheets, 0),
                            std::vector<std::uint32_t>(sheets, 0)},
      hexproof::MetricProfile::kPaper);
  const hexproof::CoverSearchInput<hexproof::SheetIds> search{cells, comps, matrix.relations()};
  t0 = Clock::now();
  const hexproof::MainSelection<hexproof::SheetIds> main = hexproof::select_main(matrix, search, false);
  const double main_s = seconds_since(t0);
  std::printf(
      "synthetic  sheets %5u  components %5u  relations %7zu  relations %.3f s  main sheets %.3f s  "
      "(%zu candidates, %zu main)\n",
      sheets, comps, rel.list().size(), rel_s, main_s, main.candidate_count, main.main.size());
}

void corpus_mesh(const std::filesystem::path& path) {
  const hexproof::HexMesh mesh = hexproof::read_mesh(path).mesh;
  const hexproof::Topology topo = hexproof::Topology::build(mesh);
  const hexproof::SingularityGraph sing = hexproof::SingularityGraph::build(topo);
  const hexproof::BaseComplex bc = hexproof::BaseComplex::build(topo, sing);
  const auto t0 = Clock::now();
  const hexproof::SheetDecomposition d(bc, hexproof::MetricProfile::kPaper);
  const double sheets_s = seconds_since(t0);
  const auto t1 = Clock::now();
  const auto duals = hexproof::analyse_dual_surfaces(mesh, topo, bc, d);
  std::size_t chords = 0;
  for (const auto& a : duals) chords += a->chords().sheets().sheet_count();
  std::printf(
      "%-22s sheets %5zu  components %5zu  sheets+relations+main %.3f s  (%zu main)  dual surfaces+chords+main "
      "chords %.3f s  (%zu chords)\n",
      path.filename().c_str(), d.sheets().sheet_count(), bc.component_count(), sheets_s, d.main().main.size(),
      seconds_since(t1), chords);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::uint32_t> targets;
  for (int i = 1; i < argc; ++i) targets.push_back(static_cast<std::uint32_t>(std::strtoul(argv[i], nullptr, 10)));
  if (targets.empty()) targets = {150, 500, 2000};
  for (std::uint32_t t : targets) synthetic(t);
  const std::filesystem::path shared(HEXPROOF_SHARED_CORPUS);
  for (const char* m : {"2024_Tong_HybridOctreeHex/dancer2.vtk", "2024_Tong_HybridOctreeHex/fertility.vtk",
                        "2023_Zoccheddu_HexBox/CAD11.mesh"}) {
    if (std::filesystem::exists(shared / m)) corpus_mesh(shared / m);
  }
  return 0;
}
