// Foundation benchmark: read + topology + validate, seconds per stage and peak memory.
//
//   bench_foundation [--grid N] [MESH ...]
//
// --grid N writes an N x N x N grid to a temporary binary .vtk first (default N = 100, i.e.
// one million hexes). With no MESH, the largest mesh of the shared corpus is used when present.
// Each mesh is measured in a fresh process so that peak memory (getrusage max RSS) belongs to
// that mesh alone. Targets on the 2-core reference machine: topology of 1M hexes under 1 s, peak
// memory under 300 bytes per hex.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "generators/grid.h"
#include "reference/io/mesh_io.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int measure(const std::string& path) {
  auto t0 = Clock::now();
  const hexproof::ReadResult r = hexproof::read_mesh(path);
  const double read_s = seconds_since(t0);
  t0 = Clock::now();
  const hexproof::Topology topo = hexproof::Topology::build(r.mesh);
  const double topo_s = seconds_since(t0);
  t0 = Clock::now();
  const hexproof::validators::ValidationReport report = hexproof::validators::validate(r.mesh, topo);
  const double validate_s = seconds_since(t0);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peak = static_cast<double>(usage.ru_maxrss) * 1024.0;
  const double hexes = static_cast<double>(r.mesh.hex_count());
  std::printf(
      "%-48s hexes %9zu  read %7.3f s  topology %7.3f s  validate %7.3f s  peak %7.1f MB (%5.0f B/hex)"
      "  topology arrays %5.0f B/hex  valid %s\n",
      std::filesystem::path(path).filename().c_str(), r.mesh.hex_count(), read_s, topo_s, validate_s, peak / 1e6,
      peak / hexes, static_cast<double>(topo.memory_bytes()) / hexes, report.valid() ? "yes" : "no");
  return 0;
}

// Runs `measure` in a fresh process (this binary again, with --measure) so that nothing the
// parent allocated, such as the generated grid, counts in the peak.
int measure_in_child(const std::string& path) {
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid < 0) return measure(path);
  if (pid == 0) {
    const char* args[] = {"/proc/self/exe", "--measure", path.c_str(), nullptr};
    execv(args[0], const_cast<char* const*>(args));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t grid = 100;
  std::vector<std::string> meshes;
  if (argc == 3 && std::string(argv[1]) == "--measure") {
    try {
      return measure(argv[2]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_foundation: %s\n", e.what());
      return 1;
    }
  }
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--grid" && i + 1 < argc) {
      grid = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    } else if (arg == "-h" || arg == "--help") {
      std::puts("usage: bench_foundation [--grid N] [MESH ...]");
      return 0;
    } else {
      meshes.push_back(arg);
    }
  }
  int failures = 0;
  if (grid > 0) {
    const auto path = std::filesystem::temp_directory_path() / ("hexproof_bench_grid_" + std::to_string(grid) + ".vtk");
    hexproof::write_mesh(hexproof::generators::make_grid(grid, grid, grid), path);
    failures += measure_in_child(path.string()) != 0;
    std::filesystem::remove(path);
  }
  if (meshes.empty()) {
    const std::filesystem::path largest =
        std::filesystem::path(HEXPROOF_SHARED_CORPUS) / "2024_Tong_HybridOctreeHex/genus3.vtk";
    if (std::filesystem::exists(largest)) {
      meshes.push_back(largest.string());
    } else {
      std::puts("(shared corpus absent: only the grid was measured)");
    }
  }
  for (const auto& m : meshes) failures += measure_in_child(m) != 0;
  return failures == 0 ? 0 : 1;
}
