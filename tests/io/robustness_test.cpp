// Deterministic damage to valid files: every prefix (truncation) and a sweep of byte changes of
// small files in every format must either read or throw ParseError, never anything else. The
// fuzzers do this at random and at length; this keeps the simplest cases in the unit tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "io_test_util.h"
#include "support/test_meshes.h"
#include "reference/io/gzip.h"

namespace hexproof {
namespace {

struct Sample {
  std::string name;
  MeshFormat format;
  std::string bytes;
};

std::vector<Sample> samples() {
  const HexMesh m = testing::hex_ring(3);
  std::vector<Sample> out = {
      {"ring.mesh", MeshFormat::kMedit, write_mesh_bytes(m, MeshFormat::kMedit, false)},
      {"ring.vtk", MeshFormat::kVtkLegacy, write_mesh_bytes(m, MeshFormat::kVtkLegacy, false)},
      {"ring.vtu", MeshFormat::kVtu, write_mesh_bytes(m, MeshFormat::kVtu, false)},
      {"ring.mesh.gz", MeshFormat::kMedit, write_mesh_bytes(m, MeshFormat::kMedit, true)},
  };
  // The fuzz seeds cover the other layouts (ASCII and 5.1 VTK, zlib and appended VTU, OVM).
  const auto seeds = testing::source_dir() / "fuzz" / "seeds";
  const std::pair<const char*, MeshFormat> dirs[] = {{"medit", MeshFormat::kMedit},
                                                     {"vtk_legacy", MeshFormat::kVtkLegacy},
                                                     {"vtu", MeshFormat::kVtu},
                                                     {"ovm", MeshFormat::kOvm}};
  for (const auto& [dir, format] : dirs) {
    if (!std::filesystem::is_directory(seeds / dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(seeds / dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      out.push_back({entry.path().filename().string(),
                     format,
                     {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}});
    }
  }
  return out;
}

// Reads; a ParseError is fine, anything else fails the test.
void read_or_parse_error(const std::string& bytes, const Sample& s, const std::string& what) {
  try {
    read_mesh_bytes(bytes, s.name, s.format);
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(s.name, 0), 0u)
        << what << ": message does not start with the name: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << s.name << " " << what << ": " << e.what();
  }
}

TEST(Robustness, EveryTruncationReadsOrGivesParseError) {
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    ASSERT_NO_THROW(read_mesh_bytes(s.bytes, s.name, s.format));
    for (std::size_t n = 0; n < s.bytes.size(); ++n) {
      read_or_parse_error(s.bytes.substr(0, n), s, "prefix " + std::to_string(n));
    }
  }
}

TEST(Robustness, ByteChangesReadOrGiveParseError) {
  const char replacements[] = {'\0', '\n', ' ', '9', '-', '<', '"', 'x', '\xff'};
  for (const Sample& s : samples()) {
    SCOPED_TRACE(s.name);
    const std::size_t step = std::max<std::size_t>(1, s.bytes.size() / 300);
    for (std::size_t at = 0; at < s.bytes.size(); at += step) {
      for (char c : replacements) {
        std::string damaged = s.bytes;
        damaged[at] = c;
        read_or_parse_error(damaged, s, "byte " + std::to_string(at));
      }
    }
  }
}

TEST(Robustness, TruncatedTextErrorsNameALine) {
  const std::string text = write_mesh_bytes(testing::hex_ring(3), MeshFormat::kMedit, false);
  for (std::size_t n = 30; n < text.size() - 10; n += 7) {
    try {
      read_mesh_bytes(text.substr(0, n), "cut.mesh", MeshFormat::kMedit);
    } catch (const ParseError& e) {
      // Either a line or, for a missing section, the file alone.
      EXPECT_TRUE(e.where() == ParseError::Where::kLine || e.where() == ParseError::Where::kFile) << e.what();
      if (e.where() == ParseError::Where::kLine) {
        EXPECT_GE(e.position(), 1u);
      }
    }
  }
}

}  // namespace
}  // namespace hexproof
