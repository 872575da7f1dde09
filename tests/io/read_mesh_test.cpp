// read_mesh / read_mesh_bytes: format from the extension, gzip by magic bytes, sniffing, and
// file-level errors.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "reference/io/gzip.h"

namespace hexproof {
namespace {

TEST(FormatFromName, Extensions) {
  bool gz = true;
  EXPECT_EQ(format_from_name("a.mesh", &gz), MeshFormat::kMedit);
  EXPECT_FALSE(gz);
  EXPECT_EQ(format_from_name("dir/A.VTK.GZ", &gz), MeshFormat::kVtkLegacy);
  EXPECT_TRUE(gz);
  EXPECT_EQ(format_from_name("a.vtu"), MeshFormat::kVtu);
  EXPECT_EQ(format_from_name("a.ovm"), MeshFormat::kOvm);
  EXPECT_EQ(format_from_name("a.ovmb"), MeshFormat::kOvm);
  EXPECT_THROW(format_from_name("a.stl"), ParseError);
}

TEST(SniffFormat, FirstBytes) {
  EXPECT_EQ(sniff_format("MeshVersionFormatted 1"), MeshFormat::kMedit);
  EXPECT_EQ(sniff_format("\xEF\xBB\xBF\n  MeshVersionFormatted 2"), MeshFormat::kMedit);
  EXPECT_EQ(sniff_format("# vtk DataFile Version 3.0\n"), MeshFormat::kVtkLegacy);
  EXPECT_EQ(sniff_format("<?xml version=\"1.0\"?>"), MeshFormat::kVtu);
  EXPECT_EQ(sniff_format("<VTKFile type="), MeshFormat::kVtu);
  EXPECT_EQ(sniff_format("OVM ASCII\n"), MeshFormat::kOvm);
  EXPECT_EQ(sniff_format("OVMB\n"), MeshFormat::kOvm);
  EXPECT_EQ(sniff_format("solid cube"), std::nullopt);
  EXPECT_EQ(sniff_format(""), std::nullopt);
}

TEST(ReadMesh, UnknownExtensionIsSniffed) {
  const std::string medit = write_mesh_bytes(testing::single_hex(), MeshFormat::kMedit, false);
  const ReadResult r = read_mesh(testing::write_temp("cube.txt", medit));
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_EQ(r.info.format, MeshFormat::kMedit);
  const ReadResult z =
      read_mesh(testing::write_temp("cube.bin", write_mesh_bytes(testing::single_hex(), MeshFormat::kVtu, true)));
  EXPECT_EQ(z.mesh, testing::single_hex());
  EXPECT_EQ(z.info.format, MeshFormat::kVtu);
  EXPECT_TRUE(z.info.gzipped);
  testing::expect_contains(testing::read_error("cube.stl", "solid cube\n"), {"cube.stl:", "unknown mesh format"});
}

TEST(ReadMesh, GzipIsRecognisedByItsMagicWhateverTheName) {
  const std::string gz = write_mesh_bytes(testing::single_hex(), MeshFormat::kVtkLegacy, true);
  const ReadResult r = read_mesh(testing::write_temp("cube_really_gz.vtk", gz));
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_TRUE(r.info.gzipped);
  // And a .gz name whose content is plain.
  const ReadResult plain = read_mesh(
      testing::write_temp("plain.mesh.gz", write_mesh_bytes(testing::single_hex(), MeshFormat::kMedit, false)));
  EXPECT_FALSE(plain.info.gzipped);
}

TEST(ReadMesh, ErrorsInsideGzipNameTheFileAndLine) {
  const std::string text = "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 zero 0\n";
  testing::expect_contains(testing::read_error("bad.mesh.gz", io::gzip(text)), {"bad.mesh.gz:5:", "found 'zero'"});
}

// gzip data is looked at before it is decompressed whole: another format or binary bytes inside
// are refused from the first 4 KiB, text that is not yet the keyword (comments) is read.
TEST(ReadMesh, GzipHeadIsCheckedBeforeTheWholeFileIsInflated) {
  const std::string vtk = write_mesh_bytes(testing::single_hex(), MeshFormat::kVtkLegacy, false);
  testing::expect_contains(testing::read_error("other.mesh.gz", io::gzip(vtk)),
                           {"other.mesh.gz:", "is a vtk-legacy file, not medit as the name says"});
  testing::expect_contains(testing::read_error("zeros.vtu.gz", io::gzip(std::string(1 << 20, '\0'))),
                           {"zeros.vtu.gz:", "not a vtu file: byte 0 of it is 0x00"});
  testing::expect_contains(testing::read_error("noise.ovm.gz", io::gzip("\x01\x02 not ovm")),
                           {"noise.ovm.gz:", "does not start like an OpenVolumeMesh file"});
  const std::string medit = write_mesh_bytes(testing::single_hex(), MeshFormat::kMedit, false);
  EXPECT_EQ(read_mesh(testing::write_temp("commented.mesh.gz", io::gzip("# made by hand\n" + medit))).mesh,
            testing::single_hex());
  testing::expect_contains(testing::read_error("nul.mesh.gz", io::gzip(medit + std::string(8, '\0'))),
                           {"nul.mesh.gz:", "not a medit file: byte " + std::to_string(medit.size()) + " of it is 0x00"});
}

TEST(ReadMesh, MissingFileAndDirectory) {
  try {
    read_mesh("/nonexistent/file.mesh");
    ADD_FAILURE();
  } catch (const ParseError& e) {
    testing::expect_contains(e.what(), {"/nonexistent/file.mesh: cannot open"});
  }
  const auto dir = testing::write_temp("probe.mesh", "").parent_path() / "folder.mesh";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(read_mesh(dir), ParseError);
}

TEST(ReadMesh, WrongFormatForTheExtensionGivesTheReadersError) {
  const std::string vtu = write_mesh_bytes(testing::single_hex(), MeshFormat::kVtu, false);
  testing::expect_contains(testing::read_error("really_vtu.vtk", vtu), {"really_vtu.vtk:1:", "not a legacy VTK file"});
  testing::expect_contains(testing::read_error("really_vtu.mesh", vtu),
                           {"really_vtu.mesh:1:", "not a Medit .mesh file"});
}

}  // namespace
}  // namespace hexproof
