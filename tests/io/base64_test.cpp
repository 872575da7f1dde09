// Base64 encoder and the piecewise decoder VTK XML needs.
#include <gtest/gtest.h>

#include "reference/io/base64.h"

namespace hexproof {
namespace {

std::string decode(std::string_view text, std::size_t n, bool* ok = nullptr) {
  io::Base64Reader r(text);
  std::string out;
  const bool good = r.read(n, out);
  if (ok) *ok = good;
  return out;
}

TEST(Base64, KnownVectors) {
  EXPECT_EQ(io::base64_encode(""), "");
  EXPECT_EQ(io::base64_encode("f"), "Zg==");
  EXPECT_EQ(io::base64_encode("fo"), "Zm8=");
  EXPECT_EQ(io::base64_encode("foo"), "Zm9v");
  EXPECT_EQ(io::base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(decode("Zm9vYmFy", 6), "foobar");
  EXPECT_EQ(decode("Zg==", 1), "f");
}

TEST(Base64, AllBytesRoundTrip) {
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  for (std::size_t n = 0; n <= all.size(); n += 37)
    EXPECT_EQ(decode(io::base64_encode(all.substr(0, n)), n), all.substr(0, n));
}

TEST(Base64, PaddedPiecesDecodeAsOneSequence) {
  // VTK may encode a header and the data separately, each padded.
  const std::string text = io::base64_encode("head") + "\n  " + io::base64_encode("body!");
  EXPECT_EQ(decode(text, 9), "headbody!");
  io::Base64Reader r(text);
  std::string out;
  ASSERT_TRUE(r.read(4, out));
  ASSERT_TRUE(r.read(5, out));
  EXPECT_EQ(out, "headbody!");
}

TEST(Base64, Errors) {
  bool ok = true;
  decode("Zm9v", 4, &ok);
  EXPECT_FALSE(ok);  // only 3 bytes there
  decode("Zm*v", 3, &ok);
  EXPECT_FALSE(ok);
  decode("Z===", 1, &ok);
  EXPECT_FALSE(ok);
  decode("Zg=a", 1, &ok);
  EXPECT_FALSE(ok);
  io::Base64Reader r("Zm9v Zm*v");
  std::string out;
  EXPECT_FALSE(r.read(6, out));
  EXPECT_EQ(r.error_offset(), 7u);
}

}  // namespace
}  // namespace hexproof
