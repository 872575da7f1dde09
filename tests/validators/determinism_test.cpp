// The validation report is the same, byte for byte, whatever the number of threads.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "generators/perturb.h"
#include "generators/polycube.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof {
namespace {

TEST(Determinism, ValidationReportDoesNotDependOnThreadCount) {
  const HexMesh m = perturb(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 14), 0.4, 11);
  ASSERT_GT(m.hex_count(), 4096u * 2);  // several blocks
  const Topology t = Topology::build(m);
  std::string one, many;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = to_json(validate(m, t)).dump();
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 8);
    many = to_json(validate(m, t)).dump();
  }
  EXPECT_EQ(one, many);
}

}  // namespace
}  // namespace hexproof
