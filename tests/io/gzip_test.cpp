// gzip and zlib helpers: round trips, multi-member files, truncation, corruption and bombs.
#include <gtest/gtest.h>

#include <functional>

#include "io_test_util.h"
#include "reference/io/gzip.h"

namespace hexproof {
namespace {

TEST(Gzip, RoundTripsAndIsDeterministic) {
  std::string data;
  for (int i = 0; i < 100000; ++i) data += std::to_string(i * 7919 % 1000) + ' ';
  const std::string gz = io::gzip(data);
  EXPECT_TRUE(io::is_gzip(gz));
  EXPECT_LT(gz.size(), data.size());
  EXPECT_EQ(io::gunzip(gz, "a.gz", 1 << 30), data);
  EXPECT_EQ(io::gzip(data), gz);
  // Modification time 0 and no file name.
  EXPECT_EQ(gz.substr(3, 5), std::string("\0\0\0\0\0", 5));
  EXPECT_EQ(io::gunzip(io::gzip(""), "empty.gz", 10), "");
}

TEST(Gzip, ConcatenatedMembersAndZeroPadding) {
  const std::string gz = io::gzip("first ") + io::gzip("second") + std::string(16, '\0');
  EXPECT_EQ(io::gunzip(gz, "multi.gz", 100), "first second");
}

TEST(Gzip, TrailingGarbage) {
  const std::string gz = io::gzip("payload");
  testing::expect_contains(testing::parse_error_of([&] { io::gunzip(gz + "junk", "junk.gz", 100); }),
                           {"junk.gz: byte " + std::to_string(gz.size()) + ":", "trailing garbage"});
}

TEST(Gzip, TruncatedAndCorrupt) {
  const std::string gz = io::gzip(std::string(5000, 'a') + "b");
  testing::expect_contains(testing::parse_error_of([&] { io::gunzip(gz.substr(0, gz.size() - 5), "cut.gz", 1 << 20); }),
                           {"cut.gz: byte " + std::to_string(gz.size() - 5) + ":", "truncated"});
  std::string bad = gz;
  bad[12] = static_cast<char>(bad[12] ^ 0x55);
  testing::expect_contains(testing::parse_error_of([&] { io::gunzip(bad, "bad.gz", 1 << 20); }),
                           {"bad.gz: byte", "corrupt gzip data"});
  std::string crc = gz;
  crc[crc.size() - 6] = static_cast<char>(crc[crc.size() - 6] ^ 1);
  testing::expect_contains(testing::parse_error_of([&] { io::gunzip(crc, "crc.gz", 1 << 20); }),
                           {"crc.gz: byte", "corrupt gzip data"});
}

TEST(Gzip, BombIsRefusedWithoutAllocating) {
  const std::string bomb = io::gzip(std::string(64 << 20, '\0'));
  EXPECT_LT(bomb.size(), 100000u);
  testing::expect_contains(testing::parse_error_of([&] { io::gunzip(bomb, "bomb.mesh.gz", 1 << 20); }),
                           {"bomb.mesh.gz: byte", "decompressed size exceeds the limit of 1048576 bytes"});
  // Through read_mesh_bytes and its options: blanks pass the look at the first bytes and meet the
  // cap; zeros are refused from those first bytes.
  ReadOptions small;
  small.max_decompressed_bytes = 1000;
  const std::string blanks = io::gzip(std::string(std::size_t{1} << 20, ' '));
  testing::expect_contains(
      testing::parse_error_of([&] { read_mesh_bytes(blanks, "bomb.vtk.gz", MeshFormat::kVtkLegacy, small); }),
      {"bomb.vtk.gz: byte", "exceeds the limit of 1000 bytes"});
  testing::expect_contains(
      testing::parse_error_of([&] { read_mesh_bytes(bomb, "bomb.vtk.gz", MeshFormat::kVtkLegacy, small); }),
      {"bomb.vtk.gz: the decompressed data is not a vtk-legacy file: byte 0 of it is 0x00"});
}

TEST(Gzip, HeadIsTheFirstBytesAcrossMembers) {
  const std::string gz = io::gzip("first ") + io::gzip(std::string(10000, 'x'));
  EXPECT_EQ(io::gunzip_head(gz, "h.gz", 8), "first xx");
  EXPECT_EQ(io::gunzip_head(io::gzip("short"), "h.gz", 4096), "short");
  EXPECT_EQ(io::gunzip_head(io::gzip(""), "h.gz", 16), "");
  // A truncated stream gives what it holds; corrupt bytes are an error naming the file.
  const std::string long_gz = io::gzip(std::string(100000, 'y'));
  EXPECT_EQ(io::gunzip_head(long_gz.substr(0, 40), "cut.gz", 16), std::string(16, 'y'));
  std::string bad = io::gzip("payload");
  bad[10] = static_cast<char>(0xff);
  testing::expect_contains(testing::parse_error_of([&] { io::gunzip_head(bad, "bad.gz", 16); }),
                           {"bad.gz: byte", "corrupt gzip data"});
}

TEST(Gzip, ZlibInflateExact) {
  const std::string data(1000, 'z');
  const std::string z = io::zlib_compress(data);
  std::string out(1000, '\0');
  EXPECT_TRUE(io::zlib_inflate_exact(z, reinterpret_cast<unsigned char*>(out.data()), out.size()));
  EXPECT_EQ(out, data);
  std::string small(999, '\0'), big(1001, '\0');
  EXPECT_FALSE(io::zlib_inflate_exact(z, reinterpret_cast<unsigned char*>(small.data()), small.size()));
  EXPECT_FALSE(io::zlib_inflate_exact(z, reinterpret_cast<unsigned char*>(big.data()), big.size()));
  EXPECT_FALSE(io::zlib_inflate_exact(z.substr(0, z.size() / 2), reinterpret_cast<unsigned char*>(out.data()), 1000));
  EXPECT_FALSE(io::zlib_inflate_exact("not zlib", reinterpret_cast<unsigned char*>(out.data()), 1000));
}

}  // namespace
}  // namespace hexproof
