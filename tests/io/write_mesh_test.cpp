// write_mesh and write_mesh_bytes: determinism, gzip, refused input (all writers).
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "reference/io/gzip.h"
#include "round_trip_util.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

using testing::kTargets;
using testing::round_trip;

TEST(WriteMesh, OutputIsDeterministic) {
  const HexMesh m = testing::awkward_grid();
  MeshFields fields;
  fields.point_data.push_back({"distance", 1, std::vector<double>(m.vertex_count(), 0.25)});
  fields.cell_ints.push_back({"block id", 1, std::vector<std::int64_t>(m.hex_count(), 3)});
  for (const auto& t : kTargets) {
    SCOPED_TRACE(t.extension);
    const std::string once =
        write_mesh_bytes(m, t.format, t.gzipped, t.format == MeshFormat::kMedit ? MeshFields{} : fields);
    const std::string twice =
        write_mesh_bytes(m, t.format, t.gzipped, t.format == MeshFormat::kMedit ? MeshFields{} : fields);
    EXPECT_EQ(once, twice);
    const auto path = testing::write_temp(std::string("det") + t.extension, "");
    write_mesh(m, path, t.format == MeshFormat::kMedit ? MeshFields{} : fields);
    EXPECT_EQ(testing::slurp(path), once);
  }
}

TEST(WriteMesh, RefuseWhatCouldNotBeReadBack) {
  HexMesh nan = testing::single_hex();
  nan.coords[4] = std::nan("");
  for (const auto& t : kTargets) {
    EXPECT_THROW(write_mesh_bytes(nan, t.format, t.gzipped), std::invalid_argument);
  }
  HexMesh dangling = testing::single_hex();
  dangling.hex_vertices[3] = 8;
  EXPECT_THROW(write_mesh_bytes(dangling, MeshFormat::kVtu, false), std::invalid_argument);
  MeshFields bad;
  bad.cell_data.push_back({"short", 1, {1.0, 2.0}});
  EXPECT_THROW(write_mesh_bytes(testing::single_hex(), MeshFormat::kVtkLegacy, false, bad), std::invalid_argument);
  EXPECT_THROW(write_mesh_bytes(testing::single_hex(), MeshFormat::kOvm, false), std::invalid_argument);
  EXPECT_THROW(write_mesh(testing::single_hex(), testing::write_temp("x.stl", "")), ParseError);
  try {
    write_mesh(testing::single_hex(), "/nonexistent-dir/out.mesh");
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/out.mesh"), std::string::npos) << e.what();
  }
}

TEST(WriteMesh, GzipOutputIsAGzipFileOfTheSameBytes) {
  const HexMesh m = make_grid(2, 1, 1);
  for (MeshFormat f : {MeshFormat::kMedit, MeshFormat::kVtkLegacy, MeshFormat::kVtu}) {
    const std::string plain = write_mesh_bytes(m, f, false);
    const std::string gz = write_mesh_bytes(m, f, true);
    ASSERT_TRUE(io::is_gzip(gz));
    EXPECT_EQ(io::gunzip(gz, "x.gz", 1 << 20), plain);
  }
}

}  // namespace
}  // namespace hexproof
