// XmlScanner on its own: the constructs it skips, the tags and attributes it hands out, the text
// pieces between tags, its limits, and the line of every malformed construct. Plus the nesting
// limit the .vtu reader puts on what it skips inside a <DataArray>.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io_test_util.h"
#include "reference/io/xml_scanner.h"

namespace hexproof {
namespace {

using io::XmlScanner;
using io::XmlTag;
using Pieces = std::vector<std::string>;

Pieces pieces(const XmlScanner& x) { return {x.text_before().begin(), x.text_before().end()}; }

// Scans `text` to its end and returns the ParseError (a test failure when there is none).
ParseError scan_error(const std::string& text) {
  XmlScanner x(text, "t.vtu");
  XmlTag tag;
  try {
    while (x.next(tag)) {
    }
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError for: " << text;
  return ParseError::in_file("", "");
}

void expect_error(const std::string& text, std::uint64_t line, const std::string& message) {
  const ParseError e = scan_error(text);
  EXPECT_EQ(e.path(), "t.vtu") << text;
  EXPECT_EQ(e.where(), ParseError::Where::kLine) << text;
  EXPECT_EQ(e.position(), line) << text << " -> " << e.what();
  EXPECT_NE(e.message().find(message), std::string::npos) << "'" << message << "' not in: " << e.what();
}

TEST(XmlScanner, EmptyTextAndTextWithoutTags) {
  XmlScanner empty("", "e.vtu");
  XmlTag tag;
  EXPECT_FALSE(empty.next(tag));
  EXPECT_TRUE(empty.text_before().empty());
  XmlScanner plain("just text", "p.vtu");
  EXPECT_FALSE(plain.next(tag));
  EXPECT_EQ(pieces(plain), (Pieces{"just text"}));
  EXPECT_EQ(plain.offset(), 9u);
  EXPECT_FALSE(plain.next(tag));
  EXPECT_TRUE(plain.text_before().empty());
}

TEST(XmlScanner, SkipsDeclarationDoctypeCommentsAndProcessingInstructions) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE VTKFile>\n<!-- a <comment> -->\n"
      "<a x=\"1\" y='two'>t1<!-- mid -->t2<?pi x?>t3</a>\n<b/>tail";
  XmlScanner x(text, "s.vtu");
  XmlTag tag;
  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.kind, XmlTag::Kind::kStart);
  EXPECT_EQ(tag.name, "a");
  EXPECT_EQ(pieces(x), (Pieces{"\n", "\n", "\n"}));  // the line ends between the skipped constructs
  EXPECT_EQ(tag.begin, text.find("<a "));
  EXPECT_EQ(tag.end, text.find("t1"));
  EXPECT_EQ(x.offset(), tag.end);
  ASSERT_EQ(tag.attributes.size(), 2u);
  EXPECT_EQ(tag.attributes[0].name, "x");
  EXPECT_EQ(tag.attributes[0].value, "1");
  EXPECT_EQ(tag.attributes[1].name, "y");
  EXPECT_EQ(tag.attributes[1].value, "two");

  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.kind, XmlTag::Kind::kEnd);
  EXPECT_EQ(tag.name, "a");
  EXPECT_TRUE(tag.attributes.empty());
  EXPECT_EQ(pieces(x), (Pieces{"t1", "t2", "t3"}));  // comment and instruction left out

  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.kind, XmlTag::Kind::kEmpty);
  EXPECT_EQ(tag.name, "b");
  EXPECT_TRUE(tag.attributes.empty());
  EXPECT_EQ(pieces(x), (Pieces{"\n"}));

  EXPECT_FALSE(x.next(tag));
  EXPECT_EQ(pieces(x), (Pieces{"tail"}));
  EXPECT_EQ(x.offset(), text.size());
}

TEST(XmlScanner, AttributesBothQuotesBlanksAndNames) {
  const std::string text = "<vtk:Data-Array_1.x  q=\"it's\"\n\tr = 'say \"hi\"' empty=\"\" />";
  XmlScanner x(text, "a.vtu");
  XmlTag tag;
  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.kind, XmlTag::Kind::kEmpty);
  EXPECT_EQ(tag.name, "vtk:Data-Array_1.x");
  ASSERT_EQ(tag.attributes.size(), 3u);
  EXPECT_EQ(tag.attribute("q"), "it's");
  EXPECT_EQ(tag.attribute("r"), "say \"hi\"");
  ASSERT_TRUE(tag.attribute("empty").has_value());
  EXPECT_EQ(*tag.attribute("empty"), "");
  EXPECT_FALSE(tag.attribute("Q").has_value());  // names are case-sensitive
  EXPECT_FALSE(tag.attribute("missing").has_value());
  EXPECT_EQ(tag.end, text.size());
  EXPECT_FALSE(x.next(tag));
}

TEST(XmlScanner, TheNextTagClearsTheAttributesOfThePreviousOne) {
  XmlScanner x("<a k='1'><b/>", "c.vtu");
  XmlTag tag;
  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.attributes.size(), 1u);
  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.name, "b");
  EXPECT_TRUE(tag.attributes.empty());
  EXPECT_FALSE(tag.attribute("k").has_value());
}

std::string tag_with_attributes(std::size_t n) {
  std::string t = "<a";
  for (std::size_t i = 0; i < n; ++i) t += " k" + std::to_string(i) + "='" + std::to_string(i) + "'";
  return t + "/>";
}

TEST(XmlScanner, AttributeLimit) {
  const std::string at_limit = tag_with_attributes(XmlScanner::kMaxAttributes);
  XmlScanner x(at_limit, "l.vtu");
  XmlTag tag;
  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.attributes.size(), 64u);
  EXPECT_EQ(tag.attribute("k63"), "63");
  expect_error("\n\n" + tag_with_attributes(XmlScanner::kMaxAttributes + 1), 3, "too many attributes in <a>");
}

TEST(XmlScanner, MalformedConstructsNameTheirLine) {
  expect_error("<a>\n<?pi never closed", 2, "unterminated processing instruction");
  expect_error("\n\n<!-- never closed -- >", 3, "unterminated comment");
  expect_error("<a>\n<![CDATA[x]]></a>", 2, "CDATA sections are not supported");
  expect_error("\n<!DOCTYPE x", 2, "unterminated DOCTYPE");
  expect_error("<a>\n< b>", 2, "expected an element name after '<'");
  expect_error("\n</>", 2, "expected an element name after '<'");
  // An unterminated tag is reported where it opens, however far it runs.
  expect_error("<a>\n<b k='1'\n\n", 2, "unterminated tag <b");
  expect_error("<a k='1'", 1, "unterminated tag <a");
  expect_error("<a>\n<b /\n>", 2, "malformed tag <b>");
  expect_error("<a>\n</a\n k='1'>", 3, "malformed end tag </a>");
  expect_error("<a\n =\"1\">", 2, "malformed attribute in <a>: unexpected '='");
  expect_error("<a\n k>", 2, "attribute k has no value");
  expect_error("<a k", 1, "attribute k has no value");
  expect_error("<a k=\n1>", 2, "attribute k value is not quoted");
  expect_error("<a\n k=\"1>", 2, "the value of attribute k has no closing quote");
  // The quote closes just before another attribute name, or a '<' sits inside the value: the
  // writer's closing quote is missing.
  expect_error("<a\n\n k=\"1\"j=\"2\">", 3, "the value of attribute k has no closing quote");
  expect_error("<a k='1>\n<b k='2'>", 1, "the value of attribute k has no closing quote");
}

TEST(XmlScanner, AcceptedCornerCases) {
  // '>' inside a value, an empty comment, blanks before the '>' of an end tag, a value running
  // over a line end.
  const std::string text = "<a k=\"x>y\" m='1\n2'><!----></a >";
  XmlScanner x(text, "k.vtu");
  XmlTag tag;
  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.attribute("k"), "x>y");
  EXPECT_EQ(tag.attribute("m"), "1\n2");
  ASSERT_TRUE(x.next(tag));
  EXPECT_EQ(tag.kind, XmlTag::Kind::kEnd);
  EXPECT_EQ(tag.name, "a");
  EXPECT_TRUE(x.text_before().empty());  // only the comment lay between the tags
  EXPECT_FALSE(x.next(tag));
}

TEST(XmlScanner, TruncatedTags) {
  expect_error("\n<", 2, "expected an element name after '<'");
  expect_error("<a>\n\n<b", 3, "unterminated tag <b");
  expect_error("<a>\n</a", 2, "unterminated tag <a");
  expect_error("<a/", 1, "malformed tag <a>");
}

// A one-hex ascii .vtu whose Points <DataArray> holds `depth` nested elements, each on its own
// line after the array's values (the reader skips elements inside a DataArray).
std::string vtu_with_nesting(int depth) {
  std::string nest, close;
  for (int i = 0; i < depth; ++i) {
    nest += "<InformationKey>\n";
    close += "</InformationKey>";
  }
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n<Points>\n"
         "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
         "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n" +
         nest + close +
         "</DataArray>\n</Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>\n"
         "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

TEST(XmlScanner, VtuReaderNestingLimitInsideDataArray) {
  const ReadResult ok = read_mesh(testing::write_temp("nest64.vtu", vtu_with_nesting(64)));
  EXPECT_EQ(ok.mesh.hex_count(), 1u);
  EXPECT_EQ(ok.mesh.coords[3], 1.0);  // values before the nested elements are the array's
  // Values on line 7, the 65th <InformationKey> on line 7 + 65.
  testing::expect_contains(testing::read_error("nest65.vtu", vtu_with_nesting(65)),
                           {"nest65.vtu:72:", "elements nested too deeply"});
}

}  // namespace
}  // namespace hexproof
