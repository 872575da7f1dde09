// A mesh with its topology, singularity graph and base complex, for structure tests: the
// pipeline's own entry point (hexproof::analyze) run up to the base complex, with views of its
// stages under short names.
#pragma once

#include <utility>

#include "reference/analysis/analysis.h"

namespace hexproof::testing {

inline AnalysisOptions structure_only() {
  AnalysisOptions o;
  o.last_stage = AnalysisStage::kStructure;
  o.validate = false;  // the structure tests check what they need themselves
  return o;
}

// Safe to move: the views point into the stages' heap block, which moves with `run`. Throws
// InternalError (from the accessors) when analyze refused the mesh, so a test on a mesh the
// structure is not defined on fails loudly.
struct Analysis {
  explicit Analysis(HexMesh m)
      : run(analyze(std::move(m), structure_only())),
        mesh(run.mesh()),
        topo(run.topology()),
        sing(run.singularities()),
        bc(run.base_complex()) {}

  hexproof::Analysis run;
  const HexMesh& mesh;
  const Topology& topo;
  const SingularityGraph& sing;
  const BaseComplex& bc;
};

inline Analysis analyse(HexMesh m) { return Analysis(std::move(m)); }

}  // namespace hexproof::testing
