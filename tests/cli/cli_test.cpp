// The hexproof command as a user meets it: exit codes, messages, JSON on stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "cli/run_hexproof.h"

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

#include "generators/grid.h"
#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::CliRun;
CliRun run(const std::string& args, bool merge_stderr = true) { return testing::run_hexproof(args, merge_stderr); }

TEST(Cli, HelpListsSubcommandsAndExitsZero) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* sub : {"validate", "convert", "generate"}) EXPECT_NE(r.output.find(sub), std::string::npos) << sub;
}

TEST(Cli, NoSubcommandIsUsageErrorTwo) { EXPECT_EQ(run("").exit_code, 2); }
TEST(Cli, UnknownOptionIsUsageErrorTwo) { EXPECT_EQ(run("validate --bogus x.mesh").exit_code, 2); }

TEST(Cli, MissingFileIsTwoAndNamesTheFile) {
  const CliRun r = run("validate /nonexistent/dir/none.mesh");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/dir/none.mesh"), std::string::npos) << r.output;
}

TEST(Cli, ParseErrorNamesFileAndLine) {
  const auto path = testing::write_temp("cli_bad.mesh",
                                        "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 0 0\n"
                                        "Hexahedra\n1\n1 2 3 4 5 6 7 9 0\nEnd\n");
  const CliRun r = run("validate " + path.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(path.string() + ":8"), std::string::npos) << r.output;
}

TEST(Cli, ValidGridValidatesWithJsonOnStdout) {
  const auto path = testing::write_temp("cli_grid.vtu", "");
  write_mesh(make_grid(3, 2, 2), path);
  const CliRun r = run("validate " + path.string() + " --json -", /*merge_stderr=*/false);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);  // nothing but JSON on stdout
  EXPECT_EQ(doc["mesh"]["hexes"], 12);
  EXPECT_EQ(doc["mesh"]["vertices"], 4 * 3 * 3);
  EXPECT_EQ(doc["valid"], true);
  EXPECT_TRUE(doc["checks"].is_array());
  EXPECT_GT(doc["quality"]["min_scaled_jacobian"].get<double>(), 0.99);
  EXPECT_EQ(doc["quality"]["inverted"], 0);
}

TEST(Cli, InvertedHexExitsOne) {
  HexMesh m = testing::single_hex();
  m.coords[3 * 6 + 2] = -2.0;  // push corner 6 far below the bottom face
  const auto path = testing::write_temp("cli_inverted.mesh", "");
  write_mesh(m, path);
  const CliRun r = run("validate " + path.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("INVALID"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inverted_hex"), std::string::npos) << r.output;
}

TEST(Cli, ConvertAndGenerateRoundTrip) {
  const auto dir = testing::write_temp("cli_marker", "").parent_path();
  const std::string grid = (dir / "cli_gen.mesh").string();
  ASSERT_EQ(run("generate grid 2 3 4 -o " + grid).exit_code, 0);
  const std::string vtk = (dir / "cli_gen.vtk.gz").string();
  ASSERT_EQ(run("convert " + grid + " " + vtk).exit_code, 0);
  EXPECT_EQ(read_mesh(vtk).mesh, read_mesh(grid).mesh);
  EXPECT_EQ(read_mesh(grid).mesh, make_grid(2, 3, 4));
}

TEST(Cli, ConvertRefusesUnknownOutputExtension) {
  const auto dir = testing::write_temp("cli_marker2", "").parent_path();
  const std::string grid = (dir / "cli_gen2.mesh").string();
  ASSERT_EQ(run("generate grid 1 1 1 -o " + grid).exit_code, 0);
  const CliRun r = run("convert " + grid + " " + (dir / "out.xyz").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown mesh format"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexproof

namespace hexproof {
namespace {

// Every generator kind writes a mesh with the promised counts; same arguments, same bytes.
TEST(CliGenerate, KindsWriteTheirMeshesDeterministically) {
  const auto dir = testing::write_temp("gen_marker", "").parent_path();
  auto file = [&](const std::string& name) { return (dir / name).string(); };
  ASSERT_EQ(run("generate polycube --voxels '0,0,0;1,0,0;0,1,0' --subdiv 2 -o " + file("l.mesh")).exit_code, 0);
  EXPECT_EQ(read_mesh(file("l.mesh")).mesh.hex_count(), 3u * 8);
  ASSERT_EQ(run("generate polycube --voxels '0,0,0;1,0,0;0,1,0' --subdiv 2 --pad -o " + file("lp.mesh")).exit_code, 0);
  // padding adds one hex per boundary quad: 14 unit faces of 4 quads each
  EXPECT_EQ(read_mesh(file("lp.mesh")).mesh.hex_count(), 24u + 14 * 4);
  ASSERT_EQ(run("generate sweep --cross-section 2 --steps 10 --quarter-turns 1 -o " + file("s.vtu")).exit_code, 0);
  EXPECT_EQ(read_mesh(file("s.vtu")).mesh.hex_count(), 40u);
  ASSERT_EQ(run("generate sweep --fan 5 --layers 3 -o " + file("f.mesh")).exit_code, 0);
  EXPECT_EQ(read_mesh(file("f.mesh")).mesh.hex_count(), 15u);
  ASSERT_EQ(run("generate dice " + file("l.mesh") + " --all --times 3 -o " + file("d.vtk")).exit_code, 0);
  EXPECT_EQ(read_mesh(file("d.vtk")).mesh.hex_count(), 24u * 27);
  ASSERT_EQ(run("generate dice " + file("l.mesh") + " --edge 0,1 --times 2 -o " + file("d1.vtk")).exit_code, 0);
  EXPECT_GT(read_mesh(file("d1.vtk")).mesh.hex_count(), 24u);
  ASSERT_EQ(run("generate extract " + file("l.mesh") + " --edge 0,1 -o " + file("e.mesh")).exit_code, 0);
  // the layer x in [0, 0.5] runs through the corner cube and the +y cube: 2 x 4 hexes go
  EXPECT_EQ(read_mesh(file("e.mesh")).mesh.hex_count(), 24u - 8);
  ASSERT_EQ(run("generate pillow " + file("l.mesh") + " --hexes 0,1 -o " + file("p.mesh")).exit_code, 0);
  // hexes 0 and 1 share a face: the shrink set has 6 + 6 - 2 boundary quads, one new hex each
  EXPECT_EQ(read_mesh(file("p.mesh")).mesh.hex_count(), 24u + 10);
  ASSERT_EQ(run("generate relabel " + file("l.mesh") + " --seed 7 -o " + file("r1.mesh")).exit_code, 0);
  ASSERT_EQ(run("generate relabel " + file("l.mesh") + " --seed 7 -o " + file("r2.mesh")).exit_code, 0);
  EXPECT_EQ(read_mesh(file("r1.mesh")).mesh, read_mesh(file("r2.mesh")).mesh);
  EXPECT_NE(read_mesh(file("r1.mesh")).mesh, read_mesh(file("l.mesh")).mesh);
  ASSERT_EQ(run("generate perturb " + file("l.mesh") + " --amplitude 0.3 --seed 4 -o " + file("j.mesh")).exit_code, 0);
  EXPECT_EQ(run("validate " + file("j.mesh")).exit_code, 0);
  ASSERT_EQ(run("generate tetsplit --shape torus --max-volume 0.05 -o " + file("t.vtu")).exit_code, 0);
  EXPECT_EQ(read_mesh(file("t.vtu")).mesh.hex_count() % 4, 0u);
  EXPECT_EQ(run("validate " + file("t.vtu")).exit_code, 0);
  ASSERT_EQ(run("generate mirror " + file("l.mesh") + " --axis y -o " + file("m.mesh")).exit_code, 0);
  EXPECT_EQ(run("validate " + file("m.mesh")).exit_code, 0);
}

TEST(CliGenerate, BadArgumentsAreUsageErrors) {
  const auto dir = testing::write_temp("gen_marker2", "").parent_path();
  const CliRun r = run("generate polycube --voxels '0,0;1' -o " + (dir / "x.mesh").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("expected x,y,z"), std::string::npos) << r.output;
  EXPECT_EQ(run("generate dice /nonexistent.mesh --all -o " + (dir / "y.mesh").string()).exit_code, 2);
}

}  // namespace
}  // namespace hexproof
