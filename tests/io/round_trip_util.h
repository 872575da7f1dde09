// Meshes that exercise the writers: awkward doubles, several hexes, and a corpus file.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

#include "generators/grid.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/hex_mesh.h"
#include "support/test_meshes.h"

namespace hexproof::testing {

// A 3x2x2 grid whose coordinates are replaced by doubles that do not print exactly in a few
// digits: random mantissas over many magnitudes, -0, subnormals, the largest finite double.
inline HexMesh awkward_grid() {
  HexMesh m = generators::make_grid(3, 2, 2);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (double& c : m.coords) c = std::ldexp(unit(rng), exponent(rng) / 10) + c;
  m.coords[0] = -0.0;
  m.coords[1] = std::numeric_limits<double>::denorm_min();
  m.coords[2] = std::numeric_limits<double>::max();
  m.coords[3] = -std::numeric_limits<double>::min();
  m.coords[4] = 0.1;
  m.coords[5] = 1.0 / 3.0;
  return m;
}

struct Target {
  const char* extension;
  MeshFormat format;
  bool gzipped;
};
inline constexpr Target kTargets[] = {
    {".mesh", MeshFormat::kMedit, false},      {".vtk", MeshFormat::kVtkLegacy, false},
    {".vtu", MeshFormat::kVtu, false},         {".mesh.gz", MeshFormat::kMedit, true},
    {".vtk.gz", MeshFormat::kVtkLegacy, true}, {".vtu.gz", MeshFormat::kVtu, true},
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline ReadResult round_trip(const HexMesh& m, const Target& t, const std::string& stem,
                             const MeshFields& fields = {}) {
  const auto path = testing::write_temp(stem + t.extension, "");
  write_mesh(m, path, fields);
  ReadResult r = read_mesh(path);
  EXPECT_EQ(r.info.format, t.format);
  EXPECT_EQ(r.info.gzipped, t.gzipped);
  return r;
}

// Round trips of generated grids, an awkward-doubles grid, an empty mesh and a few corpus files
// through one writer target.
inline void check_round_trips(const Target& t) {
  SCOPED_TRACE(t.extension);
  const HexMesh awkward = awkward_grid();
  const ReadResult r = round_trip(awkward, t, "awkward");
  EXPECT_EQ(r.mesh, awkward);
  ASSERT_EQ(r.mesh.coords.size(), awkward.coords.size());
  for (std::size_t i = 0; i < awkward.coords.size(); ++i) {
    EXPECT_EQ(std::signbit(r.mesh.coords[i]), std::signbit(awkward.coords[i])) << i;  // -0 stays -0
  }
  using generators::make_grid;
  for (const HexMesh& m : {make_grid(1, 1, 1), make_grid(4, 3, 2), make_grid(10, 1, 7), hex_ring(7), HexMesh{}}) {
    EXPECT_EQ(round_trip(m, t, "grid").mesh, m);
  }
  if (!shared_corpus_present()) {
    std::cout << "[ SKIPPED  ] shared corpus absent; corpus round trips through " << t.extension << " not run\n";
    return;
  }
  for (const char* file : {"2023_Zoccheddu_HexBox/Ghost.mesh", "2022_Yu_HexDom/rockerarm3_hex.vtk",
                           "2024_Tong_HybridOctreeHex/bird.vtk", "OpenVolumeMesh_testdata/Cylinder.ovm"}) {
    SCOPED_TRACE(file);
    const HexMesh m = read_mesh(shared_corpus() / file).mesh;
    EXPECT_EQ(round_trip(m, t, "corpus").mesh, m);
  }
}

}  // namespace hexproof::testing
