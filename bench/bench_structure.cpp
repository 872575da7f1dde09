// Structure benchmark: singularity graph + base complex, seconds per stage.
//
//   bench_structure [--grid N] [MESH ...]
//
// Defaults: a 100^3 grid (one million hexes) and the largest meshes of the shared corpus when
// present. Target on the 2-core reference machine: under 1 s per million hexes for
// singularities + base complex ([Xu18] Table 3 needed 15.4 s for 114k hexes).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "generators/grid.h"
#include "reference/base_complex/base_complex.h"
#include "reference/io/mesh_io.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

using namespace hexproof::generators;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void measure(const std::string& name, const hexproof::HexMesh& mesh) {
  auto t0 = Clock::now();
  const hexproof::Topology topo = hexproof::Topology::build(mesh);
  const double topo_s = seconds_since(t0);
  t0 = Clock::now();
  const hexproof::SingularityGraph sing = hexproof::SingularityGraph::build(topo);
  const double sing_s = seconds_since(t0);
  t0 = Clock::now();
  const hexproof::BaseComplex bc = hexproof::BaseComplex::build(topo, sing);
  const double bc_s = seconds_since(t0);
  const double per_million = (sing_s + bc_s) / (static_cast<double>(mesh.hex_count()) / 1e6);
  std::printf(
      "%-28s hexes %9zu  topology %6.3f s  singularities %6.3f s  base complex %6.3f s  "
      "(%5.2f s per 1M hexes)  curves %zu  components %zu\n",
      name.c_str(), mesh.hex_count(), topo_s, sing_s, bc_s, per_million, sing.curve_count(), bc.component_count());
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t grid = 100;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--grid" && i + 1 < argc) {
      grid = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    } else if (arg == "-h" || arg == "--help") {
      std::puts("usage: bench_structure [--grid N] [MESH ...]");
      return 0;
    } else {
      meshes.push_back(arg);
    }
  }
  if (grid > 0) measure("grid " + std::to_string(grid) + "^3", hexproof::generators::make_grid(grid, grid, grid));
  if (meshes.empty()) {
    const std::filesystem::path shared(HEXPROOF_SHARED_CORPUS);
    for (const char* m : {"2024_Tong_HybridOctreeHex/genus3.vtk", "2024_Tong_HybridOctreeHex/dancer2.vtk",
                          "2022_Yu_HexDom/igea_hex_fine.vtk", "cinolib_examples/rockerarm.mesh"}) {
      if (std::filesystem::exists(shared / m)) meshes.push_back((shared / m).string());
    }
  }
  for (const auto& m : meshes) {
    try {
      measure(std::filesystem::path(m).filename().string(), hexproof::read_mesh(m).mesh);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_structure: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
