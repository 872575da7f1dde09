// polylines_vtu writes what it is given as cells: malformed offsets or a point id without its
// point would make a file ParaView misreads, so they are refused (UsageError).
#include "reference/export/polyline_vtu.h"

#include <gtest/gtest.h>

#include <string>

#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

// Two points joined by one line.
Polylines segment() {
  Polylines l;
  l.points = {0, 0, 0, 1, 0, 0};
  l.point_ids = {0, 1};
  l.offsets = {0, 2};
  return l;
}

TEST(PolylineVtu, AWellFormedSegmentIsWritten) {
  const std::string vtu = polylines_vtu(segment());
  EXPECT_NE(vtu.find("NumberOfPoints=\"2\" NumberOfCells=\"1\""), std::string::npos) << vtu;
}

TEST(PolylineVtu, MalformedLinesAreUsageErrors) {
  Polylines bad_id = segment();
  bad_id.point_ids[1] = 2;
  EXPECT_THROW(polylines_vtu(bad_id), UsageError);
  Polylines short_offsets = segment();
  short_offsets.offsets = {0, 1};
  EXPECT_THROW(polylines_vtu(short_offsets), UsageError);
  Polylines decreasing = segment();
  decreasing.offsets = {0, 2, 1, 2};
  EXPECT_THROW(polylines_vtu(decreasing), UsageError);
  Polylines no_offsets = segment();
  no_offsets.offsets.clear();
  EXPECT_THROW(polylines_vtu(no_offsets), UsageError);
  Polylines types = segment();
  types.cell_types = {4, 4};
  EXPECT_THROW(polylines_vtu(types), UsageError);
}

}  // namespace
}  // namespace hexproof
