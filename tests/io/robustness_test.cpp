// Deterministic damage to valid files: every prefix (truncation) and a sweep of byte changes of
// small files in every format must either read or throw ParseError, never anything else. The
// fuzzers do this at random and at length; this keeps the simplest cases in the unit tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>

#include "generators/polygon_soup_reader.h"
#include "io_test_util.h"
#include "reference/io/gzip.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

struct Sample {
  std::string name;
  MeshFormat format;
  std::string bytes;
};

// fuzz/seeds/<dir> and fuzz/findings/<dir> hold one reader's files each.
constexpr std::pair<const char*, MeshFormat> kReaderDirs[] = {{"medit", MeshFormat::kMedit},
                                                              {"vtk_legacy", MeshFormat::kVtkLegacy},
                                                              {"vtu", MeshFormat::kVtu},
                                                              {"ovm", MeshFormat::kOvm}};

Sample sample_from(const std::filesystem::path& path, MeshFormat format) {
  std::ifstream in(path, std::ios::binary);
  return {path.filename().string(), format, {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}};
}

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
  for (const auto& [dir, format] : kReaderDirs) {
    if (!std::filesystem::is_directory(seeds / dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(seeds / dir))
      out.push_back(sample_from(entry.path(), format));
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

// The inputs the fuzzers once failed on (fuzz/findings/<reader>/, the surface fuzzer's too): each reads or gives a
// ParseError now, which the sanitized build checks for the undefined behaviour they showed.
TEST(Robustness, EachFuzzFindingReadsOrGivesParseError) {
  const auto findings = testing::source_dir() / "fuzz" / "findings";
  std::size_t n = 0;
  for (const auto& [dir, format] : kReaderDirs) {
    if (!std::filesystem::is_directory(findings / dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(findings / dir)) {
      const Sample s = sample_from(entry.path(), format);
      SCOPED_TRACE(s.name);
      read_or_parse_error(s.bytes, s, "as found");
      ++n;
    }
  }
  // The surface fuzzer's findings (fuzz/findings/surface/), read as each surface format.
  if (std::filesystem::is_directory(findings / "surface")) {
    for (const auto& entry : std::filesystem::directory_iterator(findings / "surface")) {
      const Sample s = sample_from(entry.path(), MeshFormat::kMedit);
      for (auto format : {generators::SoupFormat::kOff, generators::SoupFormat::kObj, generators::SoupFormat::kStl}) {
        try {
          generators::read_polygon_soup(s.bytes, s.name, format);
        } catch (const ParseError&) {
        } catch (const std::exception& e) {
          ADD_FAILURE() << s.name << ": " << e.what();
        }
      }
      ++n;
    }
  }
  EXPECT_GE(n, 1u);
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

// Each integer written as text (a count, an id, an offset, an attribute value) set in turn to
// the extremes of 32- and 64-bit integers: a reader that adds, subtracts or multiplies what it
// read before checking it overflows here, which the sanitized build reports (a fuzz finding:
// two far-apart vtu offsets overflowed their difference).
TEST(Robustness, EachIntegerSetToAnExtremeReadsOrGivesParseError) {
  const char* const extremes[] = {"-9223372036854775808", "9223372036854775807", "18446744073709551615", "-4294967296",
                                  "4294967296",           "-2147483649",         "2147483648",           "-1"};
  const auto separator = [](char c) { return std::string_view(" \t\r\n\"'<>=", 8).find(c) != std::string_view::npos; };
  const auto is_integer = [](std::string_view t) {
    if (!t.empty() && t[0] == '-') t.remove_prefix(1);
    return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  std::size_t swept = 0;
  for (const Sample& s : samples()) {
    if (s.bytes.rfind("\x1f\x8b", 0) == 0) continue;  // gzip: its integers are not text
    SCOPED_TRACE(s.name);
    for (std::size_t at = 0; at < s.bytes.size();) {
      if (separator(s.bytes[at])) {
        ++at;
        continue;
      }
      std::size_t end = at;
      while (end < s.bytes.size() && !separator(s.bytes[end])) ++end;
      if (is_integer(std::string_view(s.bytes).substr(at, end - at))) {
        ++swept;
        for (const char* value : extremes) {
          std::string damaged = s.bytes;
          damaged.replace(at, end - at, value);
          read_or_parse_error(damaged, s, "integer at byte " + std::to_string(at) + " set to " + value);
        }
      }
      at = end;
    }
  }
  EXPECT_GT(swept, 400u);  // the samples' text integers were found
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
