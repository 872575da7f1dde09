#include "reference/export/explorer_gzip.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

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

TEST(ExplorerGzip, PiecesInflateBackToTheirBytes) {
  // Empty, one piece, and cuts into several pieces with a short last one.
  const std::size_t mb = std::size_t{1} << 20;
  for (std::size_t n : {std::size_t{0}, std::size_t{1000}, (std::size_t{3} << 20) + 777}) {
    const std::string data = sample(n);
    const std::vector<std::size_t> cuts = payload_cuts(n, 5000, mb);
    const std::vector<std::string> gz = gzip_pieces(data, cuts);
    ASSERT_EQ(gz.size(), cuts.size() + 1) << n << " bytes";
    std::string back;
    for (const std::string& piece : gz) {
      ASSERT_TRUE(io::is_gzip(piece));
      back += io::gunzip(piece, "test", n + 1);
    }
    EXPECT_EQ(back, data) << n << " bytes";
    // Each piece is one cut's range on its own.
    if (!cuts.empty()) {
      EXPECT_EQ(io::gunzip(gz[0], "test", n + 1), data.substr(0, cuts[0]));
    }
  }
  EXPECT_THROW(gzip_pieces("abc", {2, 1}), std::invalid_argument);
  EXPECT_THROW(gzip_pieces("abc", {4}), std::invalid_argument);
}

TEST(ExplorerGzip, CutsPutTheFirstPieceThenBlocks) {
  EXPECT_EQ(payload_cuts(1000, 10, 1000), std::vector<std::size_t>{});  // small: one piece
  EXPECT_EQ(payload_cuts(2500, 10, 1000), (std::vector<std::size_t>{10, 1010, 2010}));
  EXPECT_EQ(payload_cuts(2500, 0, 1000), (std::vector<std::size_t>{1000, 2000}));  // no first piece
  EXPECT_EQ(payload_cuts(2500, 2500, 1000), (std::vector<std::size_t>{1000, 2000}));
}

TEST(ExplorerGzip, PiecesCompressAndRepeatByteForByte) {
  const std::string data = sample((std::size_t{2} << 20) + 5);
  const std::vector<std::size_t> cuts = payload_cuts(data.size(), 0, std::size_t{1} << 20);
  const std::vector<std::string> gz = gzip_pieces(data, cuts);
  std::size_t size = 0;
  for (const std::string& piece : gz) size += piece.size();
  // Smaller than one zlib stream of it all at the fastest level, pieces and all.
  uLongf whole = compressBound(static_cast<uLong>(data.size()));
  std::string one(whole, '\0');
  ASSERT_EQ(compress2(reinterpret_cast<Bytef*>(one.data()), &whole, reinterpret_cast<const Bytef*>(data.data()),
                      static_cast<uLong>(data.size()), Z_BEST_SPEED),
            Z_OK);
  EXPECT_LT(static_cast<double>(size), static_cast<double>(whole));
  EXPECT_EQ(gz, gzip_pieces(data, cuts));
}

}  // namespace
}  // namespace hexproof
