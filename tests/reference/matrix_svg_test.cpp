// matrix_svg indexes the matrix with the members it is given: a class the matrix does not have,
// or one listed twice, is the caller's mistake and is refused before any row is read.
#include "reference/export/matrix_svg.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "generators/grid.h"
#include "reference/analysis/analysis.h"
#include "reference/mesh/errors.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

TEST(MatrixSvg, MembersMustBeDistinctClassesOfTheMatrix) {
  const Analysis a = analyze(make_grid(2, 2, 2));
  const SheetMatrix& m = a.sheets().matrix();
  ASSERT_EQ(m.size(), 3u);  // a grid's base complex is one cube: three sheets
  const std::vector<SheetId> all{SheetId(0), SheetId(1), SheetId(2)}, missing{SheetId(0), SheetId(3)},
      twice{SheetId(1), SheetId(1)};
  const std::string svg = matrix_svg(m, all, "all");
  EXPECT_NE(svg.find("<svg "), std::string::npos) << svg.substr(0, 80);
  EXPECT_THROW(matrix_svg(m, missing, "missing"), UsageError);
  EXPECT_THROW(matrix_svg(m, twice, "twice"), UsageError);
}

}  // namespace
}  // namespace hexproof
