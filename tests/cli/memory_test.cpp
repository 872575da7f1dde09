// Memory on every input: decompression bombs and endless files are refused, with the file named,
// inside a child shell whose address space is capped by `ulimit -v` (so an attempt to decode
// them whole would fail with "out of memory", not the refusal asserted here).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "cli/run_hexproof.h"
#include "reference/io/base64.h"
#include "reference/io/gzip.h"
#include "support/test_meshes.h"

namespace hexproof {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;

constexpr const char* kAddressSpaceKiB = "1000000";  // about 1 GB: the project's memory rule

CliRun run_capped(const std::string& args) {
  return testing::run_hexproof("--version >/dev/null && ulimit -v " + std::string(kAddressSpaceKiB) + " && " +
                               testing::hexproof_binary() + " " + args);
}

void expect_in(const CliRun& r, std::initializer_list<std::string> pieces) {
  for (const std::string& p : pieces)
    EXPECT_NE(r.output.find(p), std::string::npos) << "missing '" << p << "' in\n" << r.output;
}

// `members` gzip members of 64 MiB of `fill` bytes each, after a gzip member holding `head`.
std::string gzip_of(const std::string& head, char fill, int members) {
  std::string out = io::gzip(head);
  const std::string fill_member = io::gzip(std::string(std::size_t{64} << 20, fill));
  for (int i = 0; i < members; ++i) out += fill_member;
  return out;
}

constexpr const char* kMeditHead = "MeshVersionFormatted 1\nDimension 3\nVertices\n";

TEST(Memory, AGzipBombIsRefusedUnderAOneGigabyteAddressSpace) {
  // 1.5 GiB of blanks after a plausible Medit header, from about 1.5 MB of gzip: text, so only the
  // decompression cap stops it.
  const std::string bomb = gzip_of(kMeditHead, ' ', 24);
  ASSERT_LT(bomb.size(), std::size_t{4} << 20);
  const fs::path p = testing::write_temp("mem_bomb.mesh.gz", bomb);
  const auto start = std::chrono::steady_clock::now();
  const CliRun r = run_capped("validate " + p.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expect_in(r, {p.string(), "decompressed size exceeds the limit"});
  EXPECT_EQ(r.output.find("out of memory"), std::string::npos) << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  // The same bytes under a name that does not say gzip (sniffed from the first decompressed bytes).
  const fs::path q = testing::write_temp("mem_bomb.data", bomb);
  const CliRun s = run_capped("validate " + q.string());
  EXPECT_EQ(s.exit_code, 2) << s.output;
  expect_in(s, {q.string(), "decompressed size exceeds the limit"});
}

TEST(Memory, GzippedZerosAreRefusedFromTheFirstDecompressedBytes) {
  // The same header followed by zeros: no Medit file holds a NUL byte, which the first 4 KiB show.
  const std::string bomb = gzip_of(kMeditHead, '\0', 24);
  for (const char* name : {"mem_zeros.mesh.gz", "mem_zeros.data"}) {
    const fs::path p = testing::write_temp(name, bomb);
    const CliRun r = run_capped("validate " + p.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    expect_in(r, {p.string(), "not a medit file: byte " + std::to_string(std::strlen(kMeditHead)) + " of it is 0x00"});
  }
}

// A VTU whose Points are zlib blocks of zeros adding up to 1.9 GB, consistent with its
// NumberOfPoints: refused from the declared sizes against the file's size, before inflating.
TEST(Memory, AVtuZlibBombConsistentWithItsCountsIsRefused) {
  const std::uint64_t block = std::uint64_t{32} << 20, blocks = 60, points = blocks * block / 24;
  const std::string compressed = io::zlib_compress(std::string(static_cast<std::size_t>(block), '\0'));
  std::string header;
  auto put = [&](std::uint64_t v) { header.append(reinterpret_cast<const char*>(&v), 8); };
  put(blocks);
  put(block);
  put(block);
  for (std::uint64_t b = 0; b < blocks; ++b) put(compressed.size());
  std::string data;
  for (std::uint64_t b = 0; b < blocks; ++b) data += compressed;
  const std::string vtu =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
      std::to_string(points) +
      "\" NumberOfCells=\"1\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" +
      io::base64_encode(header) + io::base64_encode(data) +
      "</DataArray>\n</Points>\n<Cells>\n"
      "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n"
      "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>\n</Cells>\n</Piece>\n"
      "</UnstructuredGrid>\n</VTKFile>\n";
  ASSERT_LT(vtu.size(), std::size_t{16} << 20);
  const fs::path p = testing::write_temp("mem_bomb.vtu", vtu);
  const CliRun r = run_capped("validate " + p.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expect_in(r, {p.string(), "decompression limit"});
  EXPECT_EQ(r.output.find("out of memory"), std::string::npos) << r.output;
}

// --max-memory: a run that needs more stops with "out of memory" naming its input (exit 2) instead
// of growing; the same run with room finishes; sizes that are not sizes are refused.
TEST(Memory, MaxMemoryStopsARunThatNeedsMoreWithTheInputNamed) {
  const fs::path grid = fs::temp_directory_path() / "hexproof-mem-grid.vtu";
  ASSERT_EQ(testing::run_hexproof("generate grid 60 60 60 -o " + grid.string()).exit_code, 0);
  const CliRun small = testing::run_hexproof("--max-memory 64M analyze " +
                                             grid.string() + " --no-lists --json /dev/null");
  EXPECT_EQ(small.exit_code, 2) << small.output;
  expect_in(small, {"out of memory while processing " + grid.string(), "(the --max-memory limit is 64M)"});
  const CliRun roomy = testing::run_hexproof("analyze " + grid.string() +
                                             " --no-lists --json /dev/null --max-memory 2G");
  EXPECT_EQ(roomy.exit_code, 0) << roomy.output;
  for (const char* bad : {"lots", "1.5Q", "10K", "-3G"}) {
    const CliRun r = testing::run_hexproof(std::string("--max-memory ") + bad + " validate " +
                                           grid.string());
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
    expect_in(r, {std::string("--max-memory ") + bad + ": give a size of at least 64M"});
  }
  fs::remove(grid);
}

TEST(Memory, DevicesAndFifosAreRefusedWithoutBlocking) {
  const fs::path fifo = fs::temp_directory_path() / "hexproof-mem-fifo.mesh";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), std::string("/dev/urandom"), fifo.string()}) {
    const auto start = std::chrono::steady_clock::now();
    // `timeout` ends a hexproof that blocks in open() (exit 124), failing the test instead of hanging it.
    const CliRun r = testing::run_hexproof("--version >/dev/null && ulimit -v " + std::string(kAddressSpaceKiB) +
                                           " && timeout 20 " + testing::hexproof_binary() + " validate " + path);
    EXPECT_EQ(r.exit_code, 2) << path << "\n" << r.output;
    expect_in(r, {path, "is not a regular file"});
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10)) << path;
  }
  fs::remove(fifo);
}

}  // namespace
}  // namespace hexproof
