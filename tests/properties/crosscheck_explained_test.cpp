// read_explained: a malformed --explained file is a ParseError naming the file and the line
// (the crosscheck command prints it and exits 2), and the rows it reads explain differences.
#include "properties/crosscheck_explained.h"

#include <gtest/gtest.h>

#include <string>

#include "reference/mesh/errors.h"
#include "support/test_meshes.h"

namespace hexproof::properties {
namespace {

ParseError parse_error_of(const std::string& name, const std::string& text) {
  try {
    read_explained(testing::write_temp(name, text));
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << name << ": no error";
  return ParseError::in_file(name, "none");
}

TEST(CrosscheckExplained, AMalformedHeaderNamesItsLine) {
  const ParseError e = parse_error_of("bad_header.tsv", "# comment\nkey\treason\n");
  EXPECT_EQ(e.where(), ParseError::Where::kLine);
  EXPECT_EQ(e.position(), 2u);
  EXPECT_NE(e.message().find("header"), std::string::npos) << e.what();
}

TEST(CrosscheckExplained, AnUnknownRuleNamesItsLine) {
  const ParseError e = parse_error_of("bad_rule.tsv", "key\trule\treason\ndual.sheets\tbigger\twhy\n");
  EXPECT_EQ(e.position(), 2u);
  EXPECT_NE(e.message().find("unknown rule 'bigger'"), std::string::npos) << e.what();
}

TEST(CrosscheckExplained, AFileWithoutHeaderOrThatCannotBeOpened) {
  EXPECT_EQ(parse_error_of("only_comments.tsv", "# nothing\n").where(), ParseError::Where::kFile);
  EXPECT_THROW(read_explained("/nonexistent/explained.tsv"), ParseError);
}

TEST(CrosscheckExplained, RowsExplainDifferencesOnTheKeysTheySelect) {
  const auto rows = read_explained(
      testing::write_temp("good.tsv", "key\trule\treason\ndual.sheets\tother>reference\tthey count rings\n"));
  ASSERT_EQ(rows.size(), 1u);
  ReportDifference more{"dual.sheets", "3 vs 4", 3.0, 4.0};
  ReportDifference fewer{"dual.sheets", "3 vs 2", 3.0, 2.0};
  EXPECT_EQ(explanation_of(rows, more), &rows[0]);
  EXPECT_EQ(explanation_of(rows, fewer), nullptr);
}

}  // namespace
}  // namespace hexproof::properties
