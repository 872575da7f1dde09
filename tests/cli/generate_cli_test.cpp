// `hexproof generate` options for quad-surface sweeps, pillow regions and smoothing, cut and octree:
// exit codes, messages, determinism, and that every mesh written validates.
#include <gtest/gtest.h>

#include "cli/run_hexproof.h"

#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "generators/extrude.h"
#include "generators/grid.h"
#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using CliResult = testing::CliRun;
CliResult run_cli(const std::string& args) { return testing::run_hexproof(args); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path in the test's temporary folder (nothing written there yet).
std::string temp(const std::string& name) {
  static const std::filesystem::path dir = testing::write_temp("generate_cli_marker", "").parent_path();
  return (dir / name).string();
}

// Generates twice: exit 0, same bytes, and `hexproof validate` accepts the mesh.
void generates_valid(const std::string& args, const std::string& name) {
  SCOPED_TRACE(args);
  const std::string a = temp(name + ".1.mesh"), b = temp(name + ".2.mesh");
  const CliResult r = run_cli("generate " + args + " -o " + a);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(run_cli("generate " + args + " -o " + b).exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  const CliResult v = run_cli("validate " + a);
  EXPECT_EQ(v.exit_code, 0) << v.output;
}

TEST(GenerateCli, SweepsOfBuiltInAndUserQuadSurfaces) {
  generates_valid("sweep --base disk --size 3 --layers 4 --height 2 --twist 5", "disk");
  generates_valid("sweep --base annulus --size 2 --revolve-steps 8", "annulus");
  generates_valid("sweep --base square --size 2 --revolve-steps 12 --twist 7.5", "square_quarter");
  generates_valid("sweep --base fan --size 6 --revolve-steps 6 --angle 90 --radius 3", "fan_wedge");
  generates_valid("sweep --base disk --size 2 --layers 2 --direction 0.2,0,1", "disk_slanted");
  const auto obj = testing::write_temp("cli_quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  generates_valid("sweep --quads " + obj.string() + " --layers 3", "obj");
  // The older forms still work, with the same meshes.
  generates_valid("sweep --cross-section 2 --steps 10 --quarter-turns 1", "quarter");
  const std::string fan = temp("cli_fan.mesh");
  ASSERT_EQ(run_cli("generate sweep --fan 5 --layers 2 -o " + fan).exit_code, 0);
  EXPECT_EQ(read_mesh(fan).mesh, extrude(polygon_fan(5), 2));
}

TEST(GenerateCli, SweepErrors) {
  const auto bad = testing::write_temp("cli_tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\n");
  CliResult r = run_cli("generate sweep --quads " + bad.string() + " -o " + temp("x.mesh"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(bad.string() + ":5"), std::string::npos) << r.output;
  r = run_cli("generate sweep --base disk --revolve-steps 8 --twist 5 -o " + temp("y.mesh"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("onto itself"), std::string::npos) << r.output;
  const auto dart = testing::write_temp("cli_dart.obj", "v 0 0 0\nv 2 0 0\nv 0.5 0.5 0\nv 0 2 0\nf 1 2 3 4\n");
  r = run_cli("generate sweep --quads " + dart.string() + " --layers 2 -o " + temp("z.mesh"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("inverted"), std::string::npos) << r.output;
  EXPECT_EQ(run_cli("generate sweep --twist 5 -o " + temp("w.mesh")).exit_code, 2);
}

TEST(GenerateCli, RandomPolycube) {
  generates_valid("polycube --random 15 --seed 3 --subdiv 2", "rpoly");
  generates_valid("polycube --random 15 --seed 3 --pad", "rpoly_pad");
  const std::string other = temp("rpoly_other.mesh");
  ASSERT_EQ(run_cli("generate polycube --random 15 --seed 4 --subdiv 2 -o " + other).exit_code, 0);
  EXPECT_NE(slurp(other), slurp(temp("rpoly.1.mesh")));
  EXPECT_EQ(run_cli("generate polycube --random 3 --voxels '0,0,0' -o " + other).exit_code, 2);
  // Four voxels winding around a lattice point: a saddle corner whose padding cannot be
  // untangled; refused (1) instead of written.
  const CliResult saddle = run_cli("generate polycube --voxels '0,0,0;0,-1,0;-1,-1,0;-1,-1,1' --pad -o " + other);
  EXPECT_EQ(saddle.exit_code, 1) << saddle.output;
  EXPECT_NE(saddle.output.find("saddle"), std::string::npos) << saddle.output;
}

TEST(GenerateCli, PillowRegionsAndSmoothing) {
  const std::string grid = temp("cli_pgrid.mesh");
  write_mesh(make_grid(4, 4, 4), grid);
  generates_valid("pillow " + grid + " --box 0.9,0.9,0.9,3.1,3.1,3.1", "pbox");
  EXPECT_EQ(read_mesh(temp("pbox.1.mesh")).mesh.hex_count(), 64u + 24);
  generates_valid("pillow " + grid + " --sphere 2,2,2,1.3 --smooth 3", "psphere");
  EXPECT_EQ(read_mesh(temp("psphere.1.mesh")).mesh.hex_count(), 64u + 24);
  const CliResult empty = run_cli("generate pillow " + grid + " --box 10,10,10,11,11,11 -o " + temp("pe.mesh"));
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.output.find("empty"), std::string::npos) << empty.output;
  EXPECT_EQ(run_cli("generate pillow " + grid + " --box 1,2,3 -o " + temp("pe.mesh")).exit_code, 2);
  EXPECT_NE(run_cli("generate pillow " + grid + " --all --box 0,0,0,1,1,1 -o " + temp("pe.mesh")).exit_code, 0);
  // Two hexes touching only along an edge: their pillow is not a manifold mesh; refused (1).
  const CliResult pinch = run_cli("generate pillow " + grid + " --hexes 0,5 -o " + temp("pp.mesh"));
  EXPECT_EQ(pinch.exit_code, 1) << pinch.output;
}

TEST(GenerateCli, GraftAroundABoundaryPatch) {
  const std::string grid = temp("cli_ggrid.mesh");
  write_mesh(make_grid(4, 4, 2), grid);
  generates_valid("graft " + grid + " --box 1,1,1.9,3,3,2.1", "graft");
  EXPECT_EQ(read_mesh(temp("graft.1.mesh")).mesh.hex_count(), 32u + 12);
  generates_valid("graft " + grid + " --sphere 2,2,2,0.8 --smooth 2", "graft_ball");
  EXPECT_EQ(run_cli("generate graft " + grid + " -o " + temp("graft.x.mesh")).exit_code, 2);
}

TEST(GenerateCli, CutCapturesASphere) {
  const std::string grid = temp("cli_cgrid.mesh");
  write_mesh(make_grid(6, 6, 6), grid);
  std::string off = "OFF\n";
  // An octahedron-free way to a round surface: write the built-in sphere through tetsplit's
  // reader format (OFF) by hand, scaled to radius 2 around (3,3,3).
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double v[12][3] = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  const int f[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  off += "12 20 0\n";
  const double scale = 2.2 / std::sqrt(1 + t * t);
  for (const auto& p : v) {
    off += std::to_string(3 + scale * p[0]) + " " + std::to_string(3 + scale * p[1]) + " " +
           std::to_string(3 + scale * p[2]) + "\n";
  }
  for (const auto& tri : f) {
    off += "3 " + std::to_string(tri[0]) + " " + std::to_string(tri[1]) + " " + std::to_string(tri[2]) + "\n";
  }
  const auto surface = testing::write_temp("cli_ico.off", off);
  generates_valid("cut " + grid + " --surface " + surface.string(), "cut");
  const CliResult r = run_cli("generate cut " + grid + " --surface " + surface.string() + " -o " + temp("cut.3.mesh"));
  EXPECT_NE(r.output.find("middle vertices"), std::string::npos) << r.output;  // two sheets by default
  EXPECT_NE(r.output.find("on the surface"), std::string::npos) << r.output;
  const std::size_t two = read_mesh(temp("cut.3.mesh")).mesh.hex_count();
  generates_valid("cut " + grid + " --surface " + surface.string() + " --layers 1", "cut_one");
  const CliResult r1 =
      run_cli("generate cut " + grid + " --surface " + surface.string() + " --layers 1 -o " + temp("cut.5.mesh"));
  EXPECT_NE(r1.output.find("interface vertices"), std::string::npos) << r1.output;
  const std::size_t one = read_mesh(temp("cut.5.mesh")).mesh.hex_count();
  EXPECT_GT(one, 216u);
  EXPECT_EQ(two - 216, 2 * (one - 216));  // two new hexes per interface quad
  EXPECT_EQ(run_cli("generate cut " + grid + " --surface " + surface.string() + " --layers 3").exit_code, 2);
  const CliResult none = run_cli("generate cut " + grid + " --surface /nonexistent.off -o " + temp("cut.4.mesh"));
  EXPECT_EQ(none.exit_code, 2);
}

TEST(GenerateCli, OctreeAroundBuiltInAndUserSurfaces) {
  generates_valid("octree --shape torus --levels 2 --resolution 4", "octree_torus");
  generates_valid("octree --shape sphere --levels 1 --resolution 6 --margin 0.5", "octree_sphere");
  const CliResult r = run_cli("generate octree --shape box-hole --levels 1 -o " + temp("octree.box.mesh"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("leaves per level"), std::string::npos) << r.output;
  // A user surface: a tetrahedron in OFF.
  const auto off = testing::write_temp("cli_tet.off",
                                       "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  generates_valid("octree --surface " + off.string() + " --levels 2 --resolution 3", "octree_tet");
  EXPECT_EQ(run_cli("generate octree --levels 9 -o " + temp("octree.bad.mesh")).exit_code, 2);
  EXPECT_EQ(run_cli("generate octree --surface /nonexistent.off -o " + temp("octree.none.mesh")).exit_code, 2);
}

// Every kind takes --seed; the deterministic ones say that it changes nothing.
TEST(GenerateCli, EveryKindTakesASeed) {
  const CliResult with = run_cli("generate grid 2 1 1 --seed 7 -o " + temp("seed.grid.1.mesh"));
  ASSERT_EQ(with.exit_code, 0) << with.output;
  EXPECT_NE(with.output.find("grid has no randomness"), std::string::npos) << with.output;
  const CliResult without = run_cli("generate grid 2 1 1 -o " + temp("seed.grid.2.mesh"));
  ASSERT_EQ(without.exit_code, 0) << without.output;
  EXPECT_EQ(without.output.find("no randomness"), std::string::npos) << without.output;
  EXPECT_EQ(slurp(temp("seed.grid.1.mesh")), slurp(temp("seed.grid.2.mesh")));
  for (const char* kind : {"tetsplit --shape sphere", "octree --levels 1", "sweep --fan 4"}) {
    const CliResult r = run_cli(std::string("generate ") + kind + " --seed 3 -o " + temp("seed.other.mesh"));
    EXPECT_EQ(r.exit_code, 0) << kind << ": " << r.output;
  }
  const CliResult relabel =
      run_cli("generate relabel " + temp("seed.grid.1.mesh") + " --seed 3 -o " + temp("seed.rel.mesh"));
  ASSERT_EQ(relabel.exit_code, 0) << relabel.output;
  EXPECT_EQ(relabel.output.find("no randomness"), std::string::npos) << relabel.output;
}

}  // namespace
}  // namespace hexproof
