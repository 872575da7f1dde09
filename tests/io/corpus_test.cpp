// Every file of the shared corpus reads with the vertex and hex counts of its MANIFEST.tsv row;
// the binary .ovmb row gives the documented "not supported" error.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

struct ManifestRow {
  std::string file, format, vertices, hexes;
};

std::vector<ManifestRow> manifest(const std::filesystem::path& dir) {
  std::ifstream in(dir / "MANIFEST.tsv");
  std::vector<ManifestRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) cells.push_back(cell);
    cells.resize(10);
    rows.push_back({cells[0], cells[5], cells[7], cells[8]});
  }
  return rows;
}

TEST(SharedCorpus, EveryManifestRowReadsWithItsCounts) {
  if (!testing::shared_corpus_present()) {
    std::cout << "[ SKIPPED  ] the shared corpus is absent (" << testing::shared_corpus()
              << "); no corpus file was read\n";
    GTEST_SKIP() << "shared corpus absent at " << testing::shared_corpus();
  }
  const auto rows = manifest(testing::shared_corpus());
  ASSERT_GT(rows.size(), 50u);
  int read = 0;
  for (const auto& row : rows) {
    SCOPED_TRACE(row.file);
    const auto path = testing::shared_corpus() / row.file;
    if (row.file.ends_with(".ovmb")) {
      try {
        read_mesh(path);
        ADD_FAILURE() << "binary .ovmb was accepted";
      } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("binary OpenVolumeMesh (.ovmb) is not supported"), std::string::npos)
            << e.what();
      }
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    ReadResult r;
    ASSERT_NO_THROW(r = read_mesh(path));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(std::to_string(r.mesh.vertex_count()), row.vertices);
    EXPECT_EQ(std::to_string(r.mesh.hex_count()), row.hexes);
    // Generous even for a Debug build; the Release reader takes milliseconds.
    EXPECT_LT(seconds, 2.0);
    ++read;
  }
  std::cout << "read " << read << " shared corpus files\n";
}

TEST(SharedCorpus, GhostRecordsItsQuadrilaterals) {
  if (!testing::shared_corpus_present()) GTEST_SKIP() << "shared corpus absent at " << testing::shared_corpus();
  const auto r = read_mesh(testing::shared_corpus() / "2023_Zoccheddu_HexBox/Ghost.mesh");
  ASSERT_EQ(r.info.skipped.size(), 1u);
  EXPECT_EQ(r.info.skipped[0], "Quadrilaterals (422)");
  EXPECT_EQ(r.info.format_detail, "medit 1");
}

TEST(ShippedCorpus, EveryManifestRowReadsWithItsCounts) {
  const auto dir = testing::shipped_corpus();
  if (!std::filesystem::exists(dir / "MANIFEST.tsv")) {
    std::cout << "[ SKIPPED  ] no shipped corpus manifest at " << dir << "\n";
    GTEST_SKIP() << "no shipped corpus manifest at " << dir;
  }
  const auto rows = manifest(dir);
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows) {
    SCOPED_TRACE(row.file);
    ReadResult r;
    ASSERT_NO_THROW(r = read_mesh(dir / row.file));
    EXPECT_EQ(std::to_string(r.mesh.vertex_count()), row.vertices);
    EXPECT_EQ(std::to_string(r.mesh.hex_count()), row.hexes);
  }
  // And no mesh file is left out of the manifest.
  std::size_t mesh_files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    try {
      format_from_name(entry.path());
      ++mesh_files;
    } catch (const ParseError&) {
    }
  }
  EXPECT_EQ(mesh_files, rows.size());
}

}  // namespace
}  // namespace hexproof
