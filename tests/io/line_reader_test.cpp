// The shared tokenizer: separators, comments, line numbers, number conversion and count checks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "io_test_util.h"
#include "reference/io/line_reader.h"

namespace hexproof {
namespace {

TEST(LineReader, TokensLinesAndComments) {
  io::LineReader in("a\tb\r\n\r\n  c # comment d\n#whole line\ne", "f.txt", '#');
  EXPECT_EQ(in.next("x"), "a");
  EXPECT_EQ(in.line(), 1u);
  EXPECT_EQ(in.next("x"), "b");
  EXPECT_EQ(in.peek(), "c");
  EXPECT_EQ(in.next("x"), "c");
  EXPECT_EQ(in.line(), 3u);
  EXPECT_EQ(in.next("x"), "e");
  EXPECT_EQ(in.line(), 5u);
  EXPECT_TRUE(in.at_end());
  testing::expect_contains(testing::parse_error_of([&] { in.next("the answer"); }),
                           {"f.txt:5:", "unexpected end of file while reading the answer"});
}

TEST(LineReader, Numbers) {
  io::LineReader in("12 -3 +4 1.5e3 -0 .5 1e999 nan 0x10 1.5.5 +-1 9223372036854775808", "n.txt");
  EXPECT_EQ(in.read_int("i"), 12);
  EXPECT_EQ(in.read_int("i"), -3);
  EXPECT_EQ(in.read_int("i"), 4);
  EXPECT_EQ(in.read_double("d"), 1500.0);
  EXPECT_TRUE(std::signbit(in.read_double("d")));
  EXPECT_EQ(in.read_double("d"), 0.5);
  testing::expect_contains(testing::parse_error_of([&] { in.read_double("d"); }),
                           {"n.txt:1:", "out of the range of a double"});
  testing::expect_contains(testing::parse_error_of([&] { in.read_double("d"); }), {"not finite"});
  testing::expect_contains(testing::parse_error_of([&] { in.read_int("i"); }),
                           {"expected an integer for i, found '0x10'"});
  testing::expect_contains(testing::parse_error_of([&] { in.read_double("d"); }),
                           {"expected a number for d, found '1.5.5'"});
  testing::expect_contains(testing::parse_error_of([&] { in.read_int("i"); }), {"found '+-1'"});
  testing::expect_contains(testing::parse_error_of([&] { in.read_int("i"); }), {"found '9223372036854775808'"});
}

TEST(LineReader, CountsAreCheckedAgainstTheBytesLeft) {
  io::LineReader ok("3\n1 2 3", "c.txt");
  EXPECT_EQ(ok.read_count("things", 1, 100), 3u);
  io::LineReader tight("4\n1 2 3", "c.txt");
  testing::expect_contains(testing::parse_error_of([&] { tight.read_count("things", 1, 100); }),
                           {"c.txt:1:", "things count 4 needs at least 7 more bytes but only 6 are left"});
  io::LineReader limit("101", "c.txt");
  testing::expect_contains(testing::parse_error_of([&] { limit.read_count("things", 0, 100); }),
                           {"things count 101 exceeds the limit of 100"});
  io::LineReader negative("-1", "c.txt");
  testing::expect_contains(testing::parse_error_of([&] { negative.read_count("things", 1, 100); }),
                           {"negative things count -1"});
}

TEST(LineReader, QuotedTokensAreSafeToPrint) {
  EXPECT_EQ(io::quoted("abc"), "'abc'");
  EXPECT_EQ(io::quoted(std::string("a\0\xff", 3)), "'a\\x00\\xff'");
  EXPECT_EQ(io::quoted(std::string(50, 'x')), "'" + std::string(40, 'x') + "...'");
}

TEST(LineReader, BytePositions) {
  io::LineReader in("abc def", "b.bin");
  in.use_byte_positions();
  in.next("x");
  in.next("x");
  testing::expect_contains(testing::parse_error_of([&] { in.fail("bad"); }), {"b.bin: byte 4: bad"});
}

}  // namespace
}  // namespace hexproof
