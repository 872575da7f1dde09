// A mesh with its topology, singularity graph and base complex, for structure tests.
#pragma once

#include <utility>

#include "reference/base_complex/base_complex.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof::testing {

struct Analysis {
  HexMesh mesh;
  Topology topo;  // views mesh's hex array, which moves with the struct
  SingularityGraph sing;
  BaseComplex bc;
};

inline Analysis analyse(HexMesh m) {
  Topology t = Topology::build(m);
  SingularityGraph s = SingularityGraph::build(t);
  BaseComplex b = BaseComplex::build(t, s);
  return {std::move(m), std::move(t), std::move(s), std::move(b)};
}

}  // namespace hexproof::testing
