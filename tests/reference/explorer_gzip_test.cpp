#include "reference/export/explorer_gzip.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include <zlib.h>

#include "reference/io/gzip.h"

namespace hexproof {
namespace {

// Bytes that compress somewhat (repeats) but not to nothing (a linear congruential stream).
std::string sample(std::size_t n) {
  std::string out(n, '\0');
  std::uint32_t x = 12345;
  for (std::size_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    out[i] = static_cast<char>(i % 7 == 0 ? (x >> 24) : (i / 5) & 0x3Fu);
  }
  return out;
}

TEST(ExplorerGzip, BlocksInflateBackToTheInput) {
  // Empty, one partial block, exactly one block, and several blocks with a partial last one.
  for (std::size_t n : {std::size_t{0}, std::size_t{1000}, std::size_t{1} << 20, (std::size_t{3} << 20) + 777}) {
    const std::string data = sample(n);
    const std::string gz = gzip_blocks(data);
    ASSERT_TRUE(io::is_gzip(gz));
    EXPECT_EQ(io::gunzip(gz, "test", n + 1), data) << n << " bytes";
  }
}

TEST(ExplorerGzip, BlocksCompressAndRepeatByteForByte) {
  const std::string data = sample((std::size_t{2} << 20) + 5);
  const std::string gz = gzip_blocks(data);
  // Each block is primed with the window before it: within 1% of one zlib stream of it all.
  uLongf whole = compressBound(static_cast<uLong>(data.size()));
  std::string one(whole, '\0');
  ASSERT_EQ(compress2(reinterpret_cast<Bytef*>(one.data()), &whole, reinterpret_cast<const Bytef*>(data.data()),
                      static_cast<uLong>(data.size()), Z_BEST_SPEED),
            Z_OK);
  EXPECT_LT(static_cast<double>(gz.size()), 1.01 * static_cast<double>(whole) + 64);
  EXPECT_EQ(gz, gzip_blocks(data));
}

}  // namespace
}  // namespace hexproof
