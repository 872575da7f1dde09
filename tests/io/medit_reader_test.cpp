// Medit .mesh reader: every quirk of the corpus files and every error path.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "reference/io/medit_reader.h"

namespace hexproof {
namespace {

using testing::expect_contains;
using testing::read_error;
using testing::read_text;

const std::string kCubeVertices =
    "Vertices\n8\n"
    "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
    "0 0 1 -1\n1 0 1 -1\n1 1 1 -1\n0 1 1 -1\n";
const std::string kCubeHex = "Hexahedra\n1\n1 2 3 4 5 6 7 8 0\n";

std::string cube(const std::string& between = "", const std::string& end = "End\n") {
  return "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices + between + kCubeHex + end;
}

TEST(MeditReader, ReadsAUnitCubeWithOneBasedIndices) {
  const ReadResult r = read_text("cube.mesh", cube());
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_EQ(r.info.format, MeshFormat::kMedit);
  EXPECT_EQ(r.info.format_detail, "medit 1");
  EXPECT_FALSE(r.info.gzipped);
  EXPECT_TRUE(r.info.skipped.empty());
}

TEST(MeditReader, DimensionOnItsOwnLine) {
  const std::string text = "MeshVersionFormatted 1\nDimension\n3\n" + kCubeVertices + kCubeHex + "End\n";
  EXPECT_EQ(read_text("two_lines.mesh", text).mesh, testing::single_hex());
}

TEST(MeditReader, ScientificNotationCrlfTabsCommentsAndNoEnd) {
  std::string text =
      "# written by hand\r\nMeshVersionFormatted 2\r\n\r\nDimension\t3\r\n# vertices follow\r\nVertices\r\n8\r\n"
      "0.0E+00\t0.0000000000000000E+00 0e0 0\r\n1.0000000000000000E+00 0 0 0\r\n"
      "1E0 1.0e+00 0 0\r\n0 1 0 0\r\n0 0 1 -1\r\n+1 0 1 -1\r\n1 1 1e0 -1\r\n0 1 1 -1\r\n"
      "Hexahedra\r\n1\r\n1 2 3 4 5 6 7 8 0 # trailing comment\r\n";
  const ReadResult r = read_text("crlf.mesh", text);
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_EQ(r.info.format_detail, "medit 2");
}

TEST(MeditReader, KeepsFullDoublePrecision) {
  const std::string text =
      "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n"
      "0.29972300000000002 -1.2178655154644720E+00 1e-300 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
      "0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n" +
      kCubeHex;
  const ReadResult r = read_text("precise.mesh", text);
  EXPECT_EQ(r.mesh.coords[0], 0.29972300000000002);
  EXPECT_EQ(r.mesh.coords[1], -1.2178655154644720E+00);
  EXPECT_EQ(r.mesh.coords[2], 1e-300);
}

TEST(MeditReader, SkipsAndRecordsSurfaceSections) {
  const std::string between =
      "Quadrilaterals\n2\n1 2 3 4 1\n5 6 7 8 1\n"
      "Triangles\n1\n1 2 3 0\n"
      "Edges\n1\n1 2 0\n"
      "Corners\n2\n1\n2\n"
      "Ridges\n1\n1\n"
      "RequiredVertices\n1\n3\n"
      "Normals\n1\n0 0 1\n"
      "NormalAtVertices\n1\n1 1\n"
      "Tangents\n1\n1 0 0\n"
      "Identifier\n\"a mesh with words\"\n"
      "Tetrahedra\n0\n";
  const ReadResult r = read_text("surfaces.mesh", cube(between));
  EXPECT_EQ(r.mesh, testing::single_hex());
  const std::vector<std::string> expected = {"Quadrilaterals (2)", "Triangles (1)",        "Edges (1)",
                                             "Corners (2)",        "Ridges (1)",           "RequiredVertices (1)",
                                             "Normals (1)",        "NormalAtVertices (1)", "Tangents (1)",
                                             "Identifier",         "Tetrahedra (0)"};
  EXPECT_EQ(r.info.skipped, expected);
}

// Edges, Ridges and Corners are carried as feature tags (0-based): with Ridges, only the Edges
// entries it lists; without, every Edges entry. Entries naming no vertex or no edge are dropped
// and counted, never an error. The mesh itself compares equal to the untagged cube.
TEST(MeditReader, CarriesFeatureTags) {
  const ReadResult plain = read_text("cube.mesh", cube());
  EXPECT_FALSE(plain.mesh.feature_tags.has_value());

  const ReadResult ridges =
      read_text("ridges.mesh", cube("Edges\n3\n1 2 0\n2 3 7\n4 99 0\nRidges\n3\n2\n3\n5\nCorners\n2\n1\n9\n"));
  EXPECT_EQ(ridges.mesh, testing::single_hex());
  ASSERT_TRUE(ridges.mesh.feature_tags.has_value());
  const FeatureTagSet& t = *ridges.mesh.feature_tags;
  EXPECT_EQ(t.edges, (std::vector<std::array<std::uint32_t, 2>>{{1, 2}}));  // ridge 2; ridge 3 has vertex 99
  EXPECT_EQ(t.corners, std::vector<std::uint32_t>{0});
  EXPECT_EQ(t.dropped, 3u);  // ridge 3 (vertex 99), ridge 5 (no such edge), corner 9 (no such vertex)

  const ReadResult edges = read_text("edges.mesh", cube("Edges\n2\n1 2 0\n5 8 1\n"));
  ASSERT_TRUE(edges.mesh.feature_tags.has_value());
  EXPECT_EQ(edges.mesh.feature_tags->edges, (std::vector<std::array<std::uint32_t, 2>>{{0, 1}, {4, 7}}));
  EXPECT_TRUE(edges.mesh.feature_tags->corners.empty());
  EXPECT_EQ(edges.mesh.feature_tags->dropped, 0u);
  EXPECT_EQ(edges.info.skipped, std::vector<std::string>{"Edges (2)"});
}

TEST(MeditReader, HexahedraBeforeVerticesAreCheckedAtTheEnd) {
  const std::string text = "MeshVersionFormatted 1\nDimension 3\n" + kCubeHex + kCubeVertices;
  EXPECT_EQ(read_text("hex_first.mesh", text).mesh, testing::single_hex());
  const std::string bad = "MeshVersionFormatted 1\nDimension 3\nHexahedra\n1\n1 2 3 4 5 6 7 9 0\n" + kCubeVertices;
  expect_contains(read_error("hex_first_bad.mesh", bad),
                  {"hex_first_bad.mesh:3:", "hex 1 references vertex 9 but the file has 8 vertices"});
}

TEST(MeditReader, HexaedraSpellingIsAccepted) {
  const std::string text = "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices + "Hexaedra\n1\n1 2 3 4 5 6 7 8 0\n";
  EXPECT_EQ(read_text("hexaedra.mesh", text).mesh, testing::single_hex());
}

TEST(MeditReader, TrailingTextAfterEndIsIgnored) {
  EXPECT_EQ(read_text("after_end.mesh", cube("", "End\nwhatever 1 2 3\n")).mesh, testing::single_hex());
}

TEST(MeditReader, RefusesNonHexVolumeCellsNamingTheSectionAndLine) {
  const std::string text = cube("Tetrahedra\n2\n1 2 3 5 0\n2 3 4 6 0\n");
  expect_contains(read_error("tets.mesh", text),
                  {"tets.mesh:13:", "2 Tetrahedra", "tetrahedron", "all-hex meshes only"});
  expect_contains(read_error("prisms.mesh", cube("Prisms\n1\n1 2 3 5 6 7 0\n")),
                  {"prisms.mesh:13:", "1 Prisms", "prism"});
  expect_contains(read_error("pyramids.mesh", cube("Pyramids\n1\n1 2 3 4 5 0\n")),
                  {"pyramids.mesh:13:", "1 Pyramids", "pyramid"});
}

TEST(MeditReader, IndexBeyondTheVertexCount) {
  const std::string text = "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices +
                           "Hexahedra\n2\n1 2 3 4 5 6 7 8 0\n1 2 3 4 5 6 7 9001 0\n";
  expect_contains(read_error("bunny.mesh", text),
                  {"bunny.mesh:16:", "hex 2 references vertex 9001 but the file has 8 vertices"});
}

TEST(MeditReader, VertexZeroIsOutOfRange) {
  const std::string text =
      "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices + "Hexahedra\n1\n0 2 3 4 5 6 7 8 0\n";
  expect_contains(read_error("zero.mesh", text), {"zero.mesh:15:", "hex 1 references vertex 0"});
}

TEST(MeditReader, TruncatedFile) {
  const std::string text =
      "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0.0000000 0.0000000 0.0000000 0\n1.000000 0.0000000";
  expect_contains(read_error("truncated.mesh", text),
                  {"truncated.mesh:6:", "unexpected end of file while reading vertex coordinate"});
  // A count the remaining bytes cannot hold is caught before reading the items.
  const std::string short_hexes = "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices + "Hexahedra\n1\n1 2 3 4 5 6";
  expect_contains(read_error("truncated_hexes.mesh", short_hexes),
                  {"truncated_hexes.mesh:14:", "Hexahedra count 1 needs at least 17 more bytes but only 12 are left"});
}

TEST(MeditReader, MissingSections) {
  expect_contains(read_error("no_hexes.mesh", "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices + "End\n"),
                  {"no_hexes.mesh:", "no Hexahedra section"});
  expect_contains(read_error("no_vertices.mesh", "MeshVersionFormatted 1\nDimension 3\nEnd\n"),
                  {"no_vertices.mesh:", "no Vertices section"});
  expect_contains(read_error("no_version.mesh", "Dimension 3\n" + kCubeVertices + kCubeHex),
                  {"no_version.mesh:1:", "expected MeshVersionFormatted"});
  expect_contains(read_error("empty.mesh", ""), {"empty.mesh:", "empty file"});
  expect_contains(read_error("no_dimension.mesh", "MeshVersionFormatted 1\n" + kCubeVertices + kCubeHex),
                  {"no_dimension.mesh:2:", "Vertices before Dimension"});
}

TEST(MeditReader, NonNumericTokens) {
  std::string text = cube();
  text.replace(text.find("1 1 0 0"), 7, "1 one 0 0");
  expect_contains(read_error("words.mesh", text), {"words.mesh:7:", "expected a number", "'one'"});
  std::string hexes = cube();
  hexes.replace(hexes.find("1 2 3 4 5"), 9, "1 2 3 x 5");
  expect_contains(read_error("word_index.mesh", hexes), {"word_index.mesh:15:", "expected an integer", "'x'"});
  expect_contains(read_error("bad_count.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\neight\n"),
                  {"bad_count.mesh:4:", "expected an integer for Vertices count", "'eight'"});
}

TEST(MeditReader, NegativeCount) {
  expect_contains(read_error("negative.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n-8\n"),
                  {"negative.mesh:4:", "negative Vertices count -8"});
}

TEST(MeditReader, CountLargerThanTheFileIsRefusedBeforeAllocating) {
  expect_contains(read_error("huge.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n4000000000\n0 0 0 0\n"),
                  {"huge.mesh:4:", "Vertices count 4000000000 needs at least", "bytes"});
  expect_contains(read_error("huge_hexes.mesh", "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices +
                                                    "Hexahedra\n100000000\n1 2 3 4 5 6 7 8 0\n"),
                  {"huge_hexes.mesh:14:", "Hexahedra count 100000000", "left in the file"});
  expect_contains(read_error("huge_quads.mesh", cube("Quadrilaterals\n99999999999\n")),
                  {"huge_quads.mesh:14:", "Quadrilaterals count 99999999999"});
  expect_contains(read_error("over_limit.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n99999999999999\n"),
                  {"over_limit.mesh:4:", "exceeds the limit"});
}

TEST(MeditReader, NanAndInfiniteCoordinatesAreRefused) {
  std::string text = cube();
  text.replace(text.find("1 1 0 0"), 7, "1 nan 0 0");
  expect_contains(read_error("nan.mesh", text), {"nan.mesh:7:", "not finite", "'nan'"});
  std::string inf = cube();
  inf.replace(inf.find("1 1 0 0"), 7, "1 -inf 0 0");
  expect_contains(read_error("inf.mesh", inf), {"inf.mesh:7:", "not finite"});
  std::string big = cube();
  big.replace(big.find("1 1 0 0"), 7, "1 1e999 0 0");
  expect_contains(read_error("big.mesh", big), {"big.mesh:7:", "out of the range of a double"});
}

TEST(MeditReader, MoreItemsThanTheCountSays) {
  const std::string text = "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices + "0 0 2 0\n" + kCubeHex;
  expect_contains(read_error("extra.mesh", text), {"extra.mesh:13:", "expected a Medit keyword, found '0'"});
}

TEST(MeditReader, UnknownKeyword) {
  expect_contains(read_error("unknown.mesh", cube("Splines\n1\n1 2\n")),
                  {"unknown.mesh:13:", "unknown Medit keyword 'Splines'"});
}

TEST(MeditReader, OnlyThreeDimensions) {
  expect_contains(read_error("flat.mesh", "MeshVersionFormatted 1\nDimension 2\nVertices\n0\n"),
                  {"flat.mesh:2:", "Dimension 2 is not supported"});
}

TEST(MeditReader, BadVersion) {
  expect_contains(read_error("v9.mesh", "MeshVersionFormatted 9\nDimension 3\n"),
                  {"v9.mesh:1:", "unsupported MeshVersionFormatted 9"});
}

TEST(MeditReader, DuplicateSections) {
  const std::string text = "MeshVersionFormatted 1\nDimension 3\n" + kCubeVertices + kCubeVertices + kCubeHex;
  expect_contains(read_error("twice.mesh", text), {"twice.mesh:13:", "second Vertices section", "line 3"});
}

TEST(MeditReader, BinaryMeshbIsRefused) {
  expect_contains(read_error("binary.mesh", std::string("\1\0\0\0\2\0\0\0", 8)),
                  {"binary.mesh: byte 0:", "binary Medit (.meshb) is not supported"});
}

TEST(MeditReader, NonNumericGarbageInASkippedSection) {
  expect_contains(read_error("garbage.mesh", cube("Quadrilaterals\n1\n1 2 3 Hexahedra 0\n")),
                  {"garbage.mesh:15:", "expected a number in section Quadrilaterals", "'Hexahedra'"});
}

// The quad surface of a sweep goes through the same reader (read_medit_quads).
TEST(MeditQuadReader, ReadsPlanarQuadsAndSkipsHexahedra) {
  const std::string text =
      "MeshVersionFormatted 2\nDimension 2\nVertices\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
      "Hexahedra\n1\n1 2 3 4 1 2 3 4 0\nQuadrilaterals\n1\n1 2 3 4 7\nEnd\n";
  const io::MeditQuadSurface s = io::read_medit_quads(text, "square.mesh");
  EXPECT_EQ(s.points, (std::vector<double>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
  ASSERT_EQ(s.quads.size(), 1u);
  EXPECT_EQ(s.quads[0], (std::array<std::uint32_t, 4>{0, 1, 2, 3}));
  EXPECT_EQ(s.lines, std::vector<std::uint64_t>{14});  // the line of the quadrilateral
}

TEST(MeditQuadReader, TheMainReadersRulesAndErrorsApply) {
  auto error = [](const std::string& text) {
    return testing::parse_error_of([&] { io::read_medit_quads(text, "q.mesh"); });
  };
  expect_contains(error("Dimension 3\nVertices\n0\n"), {"q.mesh:1:", "expected MeshVersionFormatted"});
  expect_contains(error("MeshVersionFormatted 1\nDimension 3\nVertices\n0\nTriangles\n1\n1 2 3 0\n"),
                  {"q.mesh:6:", "1 triangles; a sweep needs quadrilaterals only"});
  expect_contains(error("MeshVersionFormatted 1\nDimension 4\n"), {"q.mesh:2:", "Dimension 4 is not supported"});
  // Quadrilaterals before Vertices: checked at the end, at the quadrilateral's own line.
  expect_contains(error("MeshVersionFormatted 1\nDimension 3\nQuadrilaterals\n2\n1 2 3 4 0\n1 2 3 5 0\n"
                        "Vertices\n4\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"),
                  {"q.mesh:6:", "quadrilateral 2 references vertex 5 but the file has 4 vertices"});
  expect_contains(error("MeshVersionFormatted 1\nDimension 3\nVertices\n0\nSplines\n1\n"),
                  {"q.mesh:5:", "unknown Medit keyword 'Splines'"});
}

}  // namespace
}  // namespace hexproof
