// Generator benchmark: seconds to make the larger synthetic meshes the property suite and
// users ask for, with their sizes. Targets on the 2-core reference machine: an octree of about
// half a million hexes under 5 s, dicing a mesh to a million hexes under 2 s, cutting a 30^3
// grid by a sphere under 5 s.
//
//   bench_generators
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "generators/cut.h"
#include "generators/dice.h"
#include "generators/grid.h"
#include "generators/octree.h"
#include "generators/surfaces.h"
#include "generators/tetgen_tetsplit.h"

using namespace hexproof::generators;

namespace {

using Clock = std::chrono::steady_clock;

void time_it(const std::string& what, const std::function<hexproof::HexMesh()>& make) {
  const auto t0 = Clock::now();
  const hexproof::HexMesh m = make();
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%-52s hexes %9zu  vertices %9zu  %7.3f s\n", what.c_str(), m.hex_count(), m.vertex_count(), s);
}

}  // namespace

int main() {
  using namespace hexproof;
  try {
    time_it("octree torus, 3 levels, resolution 6", [] {
      return octree_around_surface(builtin_surface("torus"), {3, 6, 0.25}).mesh;
    });
    time_it("octree sphere, 2 levels, resolution 8", [] {
      return octree_around_surface(builtin_surface("sphere"), {2, 8, 0.25}).mesh;
    });
    time_it("tetsplit sphere, max volume 0.0005", [] { return tetsplit(builtin_surface("sphere"), {1.414, 0.0005}); });
    time_it("dice all x5 of a 20^3 grid", [] { return dice(make_grid(20, 20, 20), 5); });
    time_it("cut of a 30^3 grid by a radius-10 sphere (two sheets)", [] {
      TriangleSurface s = sphere_surface(3);
      for (std::size_t p = 0; p < s.points.size(); ++p) s.points[p] = 15 + 10 * s.points[p];
      return cut(make_grid(30, 30, 30), s).mesh;
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_generators: %s\n", e.what());
    return 1;
  }
  return 0;
}
