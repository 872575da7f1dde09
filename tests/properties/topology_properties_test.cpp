// RapidCheck properties of Topology on random grids, random renumberings and random rotations
// of each hex. The seed and case count come from RC_PARAMS (CI fixes the seed).
#include "properties/topology_properties.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "generators/grid.h"
#include "generators/relabel.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

struct GridCase {
  std::uint32_t nx, ny, nz;
  std::uint64_t seed;
};

rc::Gen<GridCase> grid_cases() {
  // Shrinks towards 1x1x1 and seed 0.
  return rc::gen::build<GridCase>(rc::gen::set(&GridCase::nx, rc::gen::inRange<std::uint32_t>(1, 5)),
                                  rc::gen::set(&GridCase::ny, rc::gen::inRange<std::uint32_t>(1, 5)),
                                  rc::gen::set(&GridCase::nz, rc::gen::inRange<std::uint32_t>(1, 5)),
                                  rc::gen::set(&GridCase::seed, rc::gen::arbitrary<std::uint64_t>()));
}

void assert_holds(const std::string& violation) { RC_ASSERT(violation == std::string()); }

RC_GTEST_PROP(TopologyProperties, HoldOnRelabelledGrids, ()) {
  const GridCase c = *grid_cases();
  const HexMesh grid = make_grid(c.nx, c.ny, c.nz);
  const HexMesh mesh = relabel(grid, c.seed);
  const Topology topo = Topology::build(mesh);
  assert_holds(properties::halffaces_round_trip(mesh, topo));
  assert_holds(properties::fans_chain(mesh, topo));
  assert_holds(properties::boundary_edges_have_two_boundary_faces(topo));
  assert_holds(properties::incidence_counts_add_up(topo));
  RC_ASSERT(topo.is_manifold());
}

RC_GTEST_PROP(TopologyProperties, RelabellingKeepsCountsAndValenceHistogram, ()) {
  const GridCase c = *grid_cases();
  const HexMesh grid = make_grid(c.nx, c.ny, c.nz);
  const Topology a = Topology::build(grid);
  const HexMesh mesh = relabel(grid, c.seed);
  const Topology b = Topology::build(mesh);
  RC_ASSERT(a.face_count() == b.face_count());
  RC_ASSERT(a.edge_count() == b.edge_count());
  RC_ASSERT(a.boundary_face_count() == b.boundary_face_count());
  auto histogram = [](const Topology& t) {
    std::vector<std::size_t> h(16, 0);
    for (std::uint32_t e = 0; e < t.edge_count(); ++e) {
      ++h[std::min<std::size_t>(15, t.edge_valence(EdgeId(e)) + (t.edge_on_boundary(EdgeId(e)) ? 8 : 0))];
    }
    return h;
  };
  RC_ASSERT(histogram(a) == histogram(b));
}

}  // namespace
}  // namespace hexproof
