// Error messages a user can act on: each names the file and says the real fault. Every input
// is a small file crafted here.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "cli/run_hexproof.h"
#include "generators/grid.h"
#include "reference/io/base64.h"
#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;

CliRun run(const std::string& args) { return testing::run_hexproof(args); }

void expect_in(const CliRun& r, std::initializer_list<std::string> pieces) {
  for (const std::string& p : pieces)
    EXPECT_NE(r.output.find(p), std::string::npos) << "missing '" << p << "' in\n" << r.output;
}

fs::path grid_file(const std::string& name) {
  const fs::path p = testing::write_temp(name, "");
  write_mesh(make_grid(2, 2, 2), p);
  return p;
}

TEST(Messages, WritingOvmNamesTheOutputBeforeReadingTheInput) {
  const CliRun r = run("convert /nonexistent/in.mesh /tmp/hexproof-msg-out.ovm");
  EXPECT_EQ(r.exit_code, 2);
  expect_in(r, {"/tmp/hexproof-msg-out.ovm", "writing OpenVolumeMesh is not supported"});
  EXPECT_EQ(r.output.find("in.mesh"), std::string::npos) << "the input was read first:\n" << r.output;
}

TEST(Messages, OperationErrorsNameTheInputFile) {
  const fs::path bad = testing::write_temp("msg_three.vtu", "");
  write_mesh(testing::three_hexes_on_one_face(), bad);
  const CliRun dice = run("generate dice --all " + bad.string() + " -o /tmp/hexproof-msg-d.mesh");
  EXPECT_NE(dice.exit_code, 0);
  expect_in(dice, {bad.string() + ": dice: the mesh is not manifold"});
}

TEST(Messages, PillowOfAnInvalidInputSaysTheInputIsInvalid) {
  // Two cubes sharing only a corner: face-manifold, so pillow runs, but not a valid mesh.
  HexMesh m = testing::cubes_sharing_vertex();
  const fs::path in = testing::write_temp("msg_corner.mesh", "");
  write_mesh(m, in);
  const CliRun r = run("generate pillow --all " + in.string() + " -o /tmp/hexproof-msg-p.mesh");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  expect_in(r, {in.string(), "the input is not a valid mesh", "hexproof validate"});
}

TEST(Messages, AnEdgeWithAVertexOutOfRangeSaysTheVertexDoesNotExist) {
  const fs::path in = grid_file("msg_grid.mesh");
  const CliRun r = run("generate dice --edge 0,99999 " + in.string() + " -o /tmp/hexproof-msg-e.mesh");
  EXPECT_EQ(r.exit_code, 2);
  expect_in(r, {in.string(), "vertex 99999 does not exist", "27 vertices"});
}

TEST(Messages, AnUnclosedQuoteIsReportedAtItsLine) {
  const std::string vtu =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n<UnstructuredGrid>\n"
      "<Piece NumberOfPoints=\"8 NumberOfCells=\"1\">\n<Points>\n"
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0</DataArray>\n";
  const fs::path p = testing::write_temp("msg_quote.vtu", vtu);
  const CliRun r = run("validate " + p.string());
  EXPECT_EQ(r.exit_code, 2);
  expect_in(r, {p.string() + ":4:", "NumberOfPoints has no closing quote"});
  // The same across lines: the value runs into the next tag.
  const fs::path q = testing::write_temp("msg_quote2.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"Unstr>\n<A>\n");
  expect_in(run("validate " + q.string()), {q.string() + ":2:", "type has no closing quote"});
}

TEST(Messages, ALegacyVtkCountThatDoesNotMatchItsBinaryDataSaysSo) {
  const fs::path good = testing::write_temp("msg_good.vtk", "");
  write_mesh(make_grid(1, 1, 1), good);  // binary legacy VTK
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t at = bytes.find("POINTS 8");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 8, "POINTS 7");
  const fs::path p = testing::write_temp("msg_count.vtk", bytes);
  const CliRun r = run("validate " + p.string());
  EXPECT_EQ(r.exit_code, 2);
  expect_in(r, {p.string(), "POINTS 7", "does the count"});
  EXPECT_EQ(r.output.find("unexpected keyword"), std::string::npos) << r.output;
}

TEST(Messages, ABinaryEntryOutOfRangeIsGivenWithItsPositionAndValue) {
  // connectivity as Float64 (allowed) with entry 3 = 2.5, not an integer.
  std::string values;
  const double ids[8] = {0, 1, 2, 2.5, 4, 5, 6, 7};
  const std::uint64_t n = sizeof ids;
  values.append(reinterpret_cast<const char*>(&n), 8);
  values.append(reinterpret_cast<const char*>(ids), sizeof ids);
  std::string points = "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1";
  const std::string vtu =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n<Points>\n"
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" +
      points +
      "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Float64\" Name=\"connectivity\" format=\"binary\">" +
      io::base64_encode(values) +
      "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>\n</Cells>\n</Piece>\n"
      "</UnstructuredGrid>\n</VTKFile>\n";
  const fs::path p = testing::write_temp("msg_entry.vtu", vtu);
  const CliRun r = run("validate " + p.string());
  EXPECT_EQ(r.exit_code, 2);
  expect_in(r, {p.string(), "entry 3 = 2.5 is not an integer"});
}

TEST(Messages, AHugeNumberIsOutOfTheRangeOfADoubleInEveryReader) {
  const std::string medit = "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n1e400 0 0 0\n";
  const std::string vtk =
      "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 1 double\n1e400 0 0\n";
  const std::string vtu =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n<UnstructuredGrid>\n"
      "<Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">\n<Points>\n"
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">1e400 0 0</DataArray>\n</Points>\n"
      "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\"></DataArray>\n"
      "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\"></DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\"></DataArray>\n</Cells>\n"
      "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  const std::string ovm = "OVM ASCII\nVertices\n1\n1e400 0 0\n";
  for (const auto& [name, text] : {std::pair{"msg_big.mesh", medit}, std::pair{"msg_big.vtk", vtk},
                                   std::pair{"msg_big.vtu", vtu}, std::pair{"msg_big.ovm", ovm}}) {
    const fs::path p = testing::write_temp(name, text);
    const CliRun r = run("validate " + p.string());
    EXPECT_EQ(r.exit_code, 2) << name;
    expect_in(r, {p.string(), "'1e400' is out of the range of a double"});
  }
}

TEST(Messages, OutputPlacesThatCannotBeWrittenSayWhy) {
  const fs::path in = grid_file("msg_out.mesh");
  const fs::path file = testing::write_temp("msg_regular_file", "x");
  const CliRun out = run("analyze " + in.string() + " --out " + file.string());
  EXPECT_EQ(out.exit_code, 2);
  expect_in(out, {file.string(), "not a folder"});
  EXPECT_EQ(out.output.find("filesystem error"), std::string::npos) << out.output;
  const CliRun json = run("validate " + in.string() + " --json /nonexistent/dir/r.json");
  EXPECT_EQ(json.exit_code, 2);
  expect_in(json, {"cannot write /nonexistent/dir/r.json: No such file or directory"});
}

TEST(Messages, AMeshWithVerticesButNoHexesHasNothingToAnalyse) {
  const fs::path p = testing::write_temp(
      "msg_empty.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n1 0 0 0\nHexahedra\n0\nEnd\n");
  for (const char* cmd : {"validate", "analyze", "constraints"}) {
    const CliRun r = run(std::string(cmd) + " " + p.string() + " --json -");
    EXPECT_EQ(r.exit_code, 1) << cmd << "\n" << r.output;
    expect_in(r, {p.string(), "no hexahedra", "nothing to validate or analyse"});
    EXPECT_EQ(r.output.find("quality"), std::string::npos) << cmd << "\n" << r.output;
    EXPECT_EQ(r.output.find("valid\""), std::string::npos) << cmd << "\n" << r.output;
  }
}

TEST(Messages, AUtf8ByteOrderMarkIsSkippedInEveryTextFormat) {
  const std::string bom = "\xEF\xBB\xBF";
  for (const char* ext : {".mesh", ".vtu"}) {
    const fs::path plain = testing::write_temp(std::string("msg_bom_plain") + ext, "");
    write_mesh(make_grid(2, 1, 1), plain);
    std::ifstream in(plain, std::ios::binary);
    const std::string text(std::istreambuf_iterator<char>(in), {});
    const fs::path p = testing::write_temp(std::string("msg_bom") + ext, bom + text);
    const CliRun r = run("validate " + p.string());
    EXPECT_EQ(r.exit_code, 0) << ext << "\n" << r.output;
    // Sniffing, too: the same bytes under a name without a known extension.
    const fs::path q = testing::write_temp(std::string("msg_bom_sniff") + ext + ".data", bom + text);
    EXPECT_EQ(run("validate " + q.string()).exit_code, 0) << ext;
  }
  const std::string vtk =
      "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0 "
      "0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";
  EXPECT_EQ(run("validate " + testing::write_temp("msg_bom.vtk", bom + vtk).string()).exit_code, 0);
  // OVM: a tetrahedron is refused for its faces, so the BOM and header were read past.
  const std::string ovm =
      "OVM ASCII\nVertices\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nEdges\n6\n0 1\n1 2\n2 0\n0 3\n1 3\n2 3\n"
      "Faces\n4\n3 0 2 4\n3 6 9 1\n3 8 11 3\n3 10 7 5\nPolyhedra\n1\n4 1 3 5 7\n";
  const fs::path o = testing::write_temp("msg_bom.ovm", bom + ovm);
  expect_in(run("validate " + o.string()), {o.string() + ":24:", "polyhedron 0 has 4 faces"});
}

TEST(Messages, AnOptionIsNotTakenAsTheValueOfTheOptionBeforeIt) {
  // `--json --progress` used to write the report to a file named "--progress".
  const fs::path mesh = grid_file("msg_option_value.mesh");
  const CliRun r = run("analyze " + mesh.string() + " --json --progress");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expect_in(r, {"--json", "got the option --progress where a value was expected"});
  EXPECT_FALSE(fs::exists("--progress"));
  const CliRun o = run("explore " + mesh.string() + " -o --profile paper");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  expect_in(o, {"got the option --profile"});
  // What must still pass: '-' for stdout, a negative number, a flag followed by an option.
  const CliRun stdout_json = run("analyze " + mesh.string() + " --json - --progress");
  EXPECT_EQ(stdout_json.exit_code, 0) << stdout_json.output;
  expect_in(stdout_json, {"\"hexes\"", "hexproof: write JSON"});
  const CliRun angle = run("constraints " + mesh.string() + " --angle -1");
  EXPECT_EQ(angle.exit_code, 2);
  EXPECT_EQ(angle.output.find("where a value was expected"), std::string::npos) << angle.output;
}

}  // namespace
}  // namespace hexproof
