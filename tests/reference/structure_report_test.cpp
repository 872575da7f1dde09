// structure_summary reads the singularity graph and the base complex through the topology's
// ids, so stages built from another topology are refused rather than read out of range.
#include "reference/report/structure_report.h"

#include <gtest/gtest.h>

#include <string>

#include "generators/grid.h"
#include "reference/mesh/errors.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

struct Stages {
  Topology topo;
  SingularityGraph sing;
  BaseComplex bc;
  explicit Stages(const HexMesh& m)
      : topo(Topology::build(m)), sing(SingularityGraph::build(topo)), bc(BaseComplex::build(topo, sing)) {}
};

TEST(StructureSummary, CountsTheStagesOfItsOwnTopology) {
  const Stages s(make_grid(2, 2, 2));
  const std::string text = structure_summary(s.topo, s.sing, s.bc);
  // The 12 box edges of two mesh edges each are the singular ones (boundary valence 1).
  EXPECT_NE(text.find("singular edges: 24 "), std::string::npos) << text;
  EXPECT_NE(text.find("H_B 1 "), std::string::npos) << text;
}

TEST(StructureSummary, RefusesASingularityGraphOfAnotherTopology) {
  const Stages small(make_grid(1, 1, 1)), large(make_grid(2, 2, 2));
  try {
    (void)structure_summary(large.topo, small.sing, large.bc);
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("singularity graph was built on another topology"), std::string::npos)
        << e.what();
  }
}

TEST(StructureSummary, RefusesABaseComplexOfAnotherTopology) {
  const Stages small(make_grid(1, 1, 1)), large(make_grid(2, 2, 2));
  try {
    (void)structure_summary(large.topo, large.sing, small.bc);
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("base complex was built on another topology"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hexproof
