// Legacy VTK cells of 8 point ids typed as something else (published files that type every
// hexahedron as a tetrahedron, 10): named as likely mislabelled hexahedra, and read as
// hexahedra with ReadOptions::retype_hex.
#include <gtest/gtest.h>

#include "io_test_util.h"

namespace hexproof {
namespace {

using testing::expect_contains;
using testing::read_error;

// Two unit cubes side by side (12 points), cell 0 typed `first`, cell 1 typed `second`, and a
// third cell of 4 ids typed `third` when it is not empty.
std::string two_cubes(const std::string& first, const std::string& second, const std::string& third = "") {
  std::string text =
      "# vtk DataFile Version 3.0\nmislabelled\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 12 float\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n2 0 0\n2 1 0\n2 0 1\n2 1 1\n";
  text += third.empty() ? "CELLS 2 18\n" : "CELLS 3 23\n";
  text += "8 0 1 2 3 4 5 6 7\n8 1 8 9 2 5 10 11 6\n";
  if (!third.empty()) text += "4 0 1 2 4\n";
  text += third.empty() ? "CELL_TYPES 2\n" : "CELL_TYPES 3\n";
  text += first + "\n" + second + "\n" + (third.empty() ? "" : third + "\n");
  return text;
}

TEST(RetypeHex, EightIdsTypedTetraAreNamedAsLikelyHexahedra) {
  expect_contains(read_error("typed10.vtk", two_cubes("10", "10")),
                  {"typed10.vtk:", "cell 0 has VTK type 10 (tetra) but carries 8 point ids",
                   "likely a mislabelled hexahedron", "--retype-hex"});
}

TEST(RetypeHex, OptionReadsEightIdCellsOfAnyTypeAsHexahedraAndCountsThem) {
  ReadOptions options;
  options.retype_hex = true;
  const ReadResult r = read_mesh(testing::write_temp("typed10_ok.vtk", two_cubes("10", "12")), options);
  EXPECT_EQ(r.mesh.hex_count(), 2u);
  EXPECT_EQ(r.info.retyped_hexes, 1u);
  EXPECT_EQ(r.mesh.hex(HexId(0))[6], 6u);  // ids kept in file order, as for type 12
  const ReadResult wedge = read_mesh(testing::write_temp("typed13_ok.vtk", two_cubes("13", "10")), options);
  EXPECT_EQ(wedge.info.retyped_hexes, 2u);
  // Without the option the same file is refused; a real tetra (4 ids) stays refused with it.
  EXPECT_EQ(read_mesh(testing::write_temp("typed12.vtk", two_cubes("12", "12"))).info.retyped_hexes, 0u);
  const auto tet = testing::write_temp("real_tet.vtk", two_cubes("12", "12", "10"));
  try {
    read_mesh(tet, options);
    ADD_FAILURE() << "a 4-point tetra was read";
  } catch (const ParseError& e) {
    expect_contains(e.what(), {"cell 2 has VTK type 10 (tetra); hexproof reads only hexahedra (12) and voxels (11)"});
  }
}

}  // namespace
}  // namespace hexproof
