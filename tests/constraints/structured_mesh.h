// A mesh with the two structures the constraints stage reads (its topology and fine dual),
// built in place and checked analysable, for the constraints tests.
#pragma once

#include <memory>
#include <utility>

#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/analysable.h"
#include "reference/topology/topology.h"

namespace hexproof::testing {

struct StructuredMesh {
  HexMesh mesh;
  Topology topo;
  FineDual dual;  // built from topo, so the three stay together (heap-held, never moved)
};

// `T` is StructuredMesh or a test's struct derived from it.
template <class T = StructuredMesh>
std::unique_ptr<T> structured(HexMesh m) {
  auto out = std::make_unique<T>();
  out->mesh = std::move(m);
  out->topo = Topology::build(out->mesh);
  require_analysable(out->mesh, out->topo);
  out->dual = FineDual::build(out->topo);
  return out;
}

}  // namespace hexproof::testing
