// Every generator and every sheet operation, over several seeds and sizes: each output passes
// the full validator, with every scaled Jacobian positive where the generator promises valid
// geometry, and the same arguments (and seed) give the same bytes. Loop counts are small so the
// suite stays fast under the sanitizers.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "generators/cut.h"
#include "generators/dice.h"
#include "generators/extract.h"
#include "generators/extrude.h"
#include "generators/graft.h"
#include "generators/grid.h"
#include "generators/octree.h"
#include "generators/perturb.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/random.h"
#include "generators/relabel.h"
#include "generators/revolve.h"
#include "generators/shrink_set.h"
#include "generators/surfaces.h"
#include "generators/sweep.h"
#include "generators/tetgen_tetsplit.h"
#include "reference/dual/fine_dual.h"
#include "reference/io/mesh_io.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

constexpr int kSeeds = 4;

std::string bytes_of(const HexMesh& m) { return write_mesh_bytes(m, MeshFormat::kMedit, false); }

// Runs `make` twice: both results must be byte-identical, valid, and (when `positive`) have
// every scaled Jacobian > 0. Returns the mesh for further use.
HexMesh check(const std::string& what, const std::function<HexMesh()>& make, bool positive = true) {
  SCOPED_TRACE(what);
  const HexMesh m = make();
  EXPECT_GT(m.hex_count(), 0u);
  EXPECT_EQ(bytes_of(make()), bytes_of(m)) << "not deterministic";
  const Topology topo = Topology::build(m);
  const ValidationReport r = validate(m, topo);
  EXPECT_TRUE(r.valid()) << format_summary(r);
  if (positive) {
    EXPECT_GT(r.quality.min_scaled_jacobian, 0.0);
    EXPECT_EQ(r.quality.inverted, 0u);
    EXPECT_EQ(r.quality.degenerate, 0u);
  }
  return m;
}

// The meshes the operations are applied to, built from the seed.
std::vector<std::pair<std::string, HexMesh>> bases(std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<std::pair<std::string, HexMesh>> out;
  const auto nx = static_cast<std::uint32_t>(1 + rng.below(3)), ny = static_cast<std::uint32_t>(1 + rng.below(3)),
             nz = static_cast<std::uint32_t>(1 + rng.below(3));
  out.emplace_back("grid", warp_grid(make_grid(nx, ny, nz), seed % 2 ? GridWarp::kSmooth : GridWarp::kAffine));
  out.emplace_back("polycube", make_polycube(random_voxels(static_cast<std::uint32_t>(3 + rng.below(8)), seed), 1));
  out.emplace_back("revolve", revolve_square(1 + static_cast<std::uint32_t>(rng.below(2)), 6, seed % 3));
  out.emplace_back("fan", extrude(polygon_fan(3 + static_cast<std::uint32_t>(rng.below(4))), 2));
  // An octree block: one refined corner cell and the transition templates around it.
  OctreeBox box;
  box.cells = {2, 1 + static_cast<std::uint32_t>(rng.below(2)), 1 + static_cast<std::uint32_t>(rng.below(2))};
  out.emplace_back(
      "octree", octree_mesh(box, 1, [](const std::array<double, 3>& lo, const std::array<double, 3>&, std::uint32_t) {
                  return lo[0] + lo[1] + lo[2] == 0;
                }).mesh);
  return out;
}

TEST(AllGenerators, FromScratchAreValidAndDeterministic) {
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    SplitMix64 rng(seed);
    const auto n = static_cast<std::uint32_t>(1 + rng.below(4));
    for (GridWarp w : {GridWarp::kNone, GridWarp::kAffine, GridWarp::kSmooth}) {
      check("grid", [&] { return warp_grid(make_grid(n, n + 1, 2), w); });
    }
    const auto count = static_cast<std::uint32_t>(2 + rng.below(20));
    const auto sub = static_cast<std::uint32_t>(1 + rng.below(2));
    check("random polycube", [&] { return make_polycube(random_voxels(count, seed), sub); });
    check("padded random polycube", [&] { return pad(make_polycube(random_voxels(count, seed), sub)); });
    for (std::uint32_t q = 0; q < 4; ++q) {
      check("revolve_square", [&] { return revolve_square(1 + (seed % 2), 5 + static_cast<std::uint32_t>(seed), q); });
    }
    check("fan", [&] { return extrude(polygon_fan(3 + static_cast<std::uint32_t>(seed)), 2); });
    for (const char* base : {"disk", "annulus", "fan", "square"}) {
      const std::uint32_t size = std::string(base) == "fan" ? 3 + static_cast<std::uint32_t>(seed) : n;
      SweepOptions ex;
      ex.layers = 1 + static_cast<std::uint32_t>(seed % 3);
      ex.twist_degrees = 7.5 * static_cast<double>(seed % 3);
      check(std::string("extrude ") + base, [&] { return sweep(builtin_quads(base, size), ex); });
      SweepOptions rev;
      rev.revolve = true;
      rev.layers = 8;
      rev.angle_degrees = seed % 2 ? 360 : 135;
      check(std::string("revolve ") + base,
            [&] { return sweep(place_for_revolve(builtin_quads(base, size), 2.0), rev); });
    }
    // A closed revolution with a quarter turn of the square: the twisted gluing.
    SweepOptions quarter;
    quarter.revolve = true;
    quarter.layers = 12;
    quarter.twist_degrees = 90.0 / 12;
    check("revolve square twist", [&] { return sweep(place_for_revolve(builtin_quads("square", 2), 2.0), quarter); });
  }
  check("tetsplit sphere", [] { return tetsplit(sphere_surface(1)); });
  for (std::uint32_t levels = 0; levels <= 2; ++levels) {
    check("octree sphere", [&] { return octree_around_surface(sphere_surface(1), {levels, 3, 0.3}).mesh; });
    check("octree torus", [&] {
      return octree_around_surface(torus_surface(2.0, 0.75, 12, 6), {levels, 4, 0.2}).mesh;
    });
  }
  check("tetsplit torus", [] { return tetsplit(torus_surface(2.0, 0.75, 12, 6)); });
}

TEST(AllGenerators, OperationsAreValidAndDeterministic) {
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (const auto& entry : bases(seed)) {
      SCOPED_TRACE(entry.first);
      const HexMesh& m = entry.second;
      check("input", [&] { return m; });
      check("pad", [&] { return pad(m); });
      check("pillow one hex", [&] {
        std::vector<std::uint8_t> shrink(m.hex_count(), 0);
        shrink[seed % m.hex_count()] = 1;
        return pillow(m, shrink);
      });
      check("pillow smoothed", [&] {
        PillowOptions o;
        o.smooth_passes = 2;
        return pillow(m, std::vector<std::uint8_t>(m.hex_count(), 1), o);
      });
      check("dice all", [&] { return dice(m, 2); });
      check("dice one sheet", [&] {
        const Topology topo = Topology::build(m);
        std::vector<std::uint8_t> flags(FineDual::build(topo).sheet_count(), 0);
        flags[seed % flags.size()] = 1;
        return dice(m, 3, flags);
      });
      check("relabel", [&] { return relabel(m, seed); });
      check("perturb", [&] { return perturb(m, 0.3, seed); });
      check("mirror", [&] { return mirror(m, static_cast<int>(seed % 3)); });
      // Extracting the sheet of the first edge of a padded mesh undoes nothing harmful.
      const HexMesh padded = pad(m);
      const auto edge = std::make_pair(padded.hex_vertices[0], padded.hex_vertices[1]);
      try {
        check("extract", [&] { return extract_sheet(padded, edge.first, edge.second); });
      } catch (const ExtractionRefused&) {
        // A refusal is a valid answer; refusals are tested in extract_test.cpp.
      }
    }
    // Same seed, same bytes; another seed, other bytes.
    const HexMesh g = make_grid(3, 2, 2);
    EXPECT_NE(bytes_of(relabel(g, seed)), bytes_of(relabel(g, seed + 100)));
    EXPECT_NE(bytes_of(perturb(g, 0.2, seed)), bytes_of(perturb(g, 0.2, seed + 100)));
    EXPECT_NE(random_voxels(20, seed), random_voxels(20, seed + 100));
  }
}

TEST(AllGenerators, CutAndGraftAreValidAndDeterministic) {
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    SplitMix64 rng(seed);
    const auto n = static_cast<std::uint32_t>(4 + rng.below(3));
    const HexMesh g = warp_grid(make_grid(n, n, n), seed % 2 ? GridWarp::kSmooth : GridWarp::kAffine);
    // A ball somewhere inside (or crossing the boundary), radius 1.2 .. 2 cells.
    const double r = 1.2 + 0.8 * rng.unit();
    const double c[3] = {n * (0.25 + 0.5 * rng.unit()), n * (0.25 + 0.5 * rng.unit()), n * (0.25 + 0.5 * rng.unit())};
    TriangleSurface ball = sphere_surface(2);
    for (std::size_t p = 0; p < ball.points.size(); ++p) ball.points[p] = c[p % 3] + r * ball.points[p];
    check("cut", [&] { return cut(g, ball).mesh; });
    check("cut one sheet", [&] {
      CutOptions o;
      o.layers = 1;
      return cut(g, ball, o).mesh;
    });
    check("graft", [&] { return graft(g, hexes_under_boundary_ball(g, {c[0], c[1], 0.0}, r)); });
    check("pillow ball", [&] {
      PillowOptions o;
      o.smooth_passes = static_cast<int>(seed % 3);
      return pillow(g, hexes_in_sphere(g, {c[0], c[1], c[2]}, r), o);
    });
  }
}

}  // namespace
}  // namespace hexproof
