// RapidCheck properties of the structure analysis on random polycubes, optionally padded and
// relabelled. Shrinking goes towards fewer voxels, subdivision 1, no padding.
#include "properties/structure_properties.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/dice.h"
#include "generators/perturb.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/relabel.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

struct PolycubeCase {
  std::vector<std::uint8_t> steps;  // each grows the polycube by one face neighbour of a voxel
  std::uint32_t subdivisions = 1;
  bool padded = false;
  std::uint64_t seed = 0;
};

std::vector<Voxel> grow(const std::vector<std::uint8_t>& steps) {
  static constexpr int dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Voxel> v = {{0, 0, 0}};
  for (std::uint8_t s : steps) {
    const Voxel& from = v[(s / 6) % v.size()];
    const Voxel next = {from[0] + dirs[s % 6][0], from[1] + dirs[s % 6][1], from[2] + dirs[s % 6][2]};
    if (std::find(v.begin(), v.end(), next) == v.end()) v.push_back(next);
  }
  return v;
}

rc::Gen<PolycubeCase> polycube_cases() {
  return rc::gen::build<PolycubeCase>(rc::gen::set(&PolycubeCase::steps, rc::gen::container<std::vector<std::uint8_t>>(
                                                                             rc::gen::inRange<std::uint8_t>(0, 60))),
                                      rc::gen::set(&PolycubeCase::subdivisions, rc::gen::inRange<std::uint32_t>(1, 3)),
                                      rc::gen::set(&PolycubeCase::padded, rc::gen::arbitrary<bool>()),
                                      rc::gen::set(&PolycubeCase::seed, rc::gen::arbitrary<std::uint64_t>()));
}

struct Analysed {
  HexMesh mesh;
  Topology topo;
  SingularityGraph sing;
  BaseComplex bc;
  FineDual dual;
};

Analysed analyse(HexMesh m) {
  Topology t = Topology::build(m);
  RC_PRE(t.is_manifold());  // voxels touching along an edge only are not a manifold mesh
  SingularityGraph s = SingularityGraph::build(t);
  BaseComplex b = BaseComplex::build(t, s);
  FineDual d = FineDual::build(t);
  return {std::move(m), std::move(t), std::move(s), std::move(b), std::move(d)};
}

HexMesh make_case(const PolycubeCase& c) {
  HexMesh m = make_polycube(
      grow(std::vector<std::uint8_t>(c.steps.begin(), c.steps.begin() + std::min<std::size_t>(c.steps.size(), 8))),
      c.subdivisions);
  RC_PRE(Topology::build(m).is_manifold());  // voxels touching along an edge only
  if (c.padded) m = pad(m);
  return m;
}

// How RapidCheck prints a counterexample (found by argument-dependent lookup).
[[maybe_unused]] void showValue(const PolycubeCase& c, std::ostream& os) {
  os << "voxels {";
  for (const Voxel& v :
       grow(std::vector<std::uint8_t>(c.steps.begin(), c.steps.begin() + std::min<std::size_t>(c.steps.size(), 8)))) {
    os << " (" << v[0] << "," << v[1] << "," << v[2] << ")";
  }
  os << " } subdivisions " << c.subdivisions << (c.padded ? " padded" : "") << " seed " << c.seed;
}

void holds(const std::string& violation) { RC_ASSERT(violation == std::string()); }

RC_GTEST_PROP(StructureProperties, HoldOnRandomPolycubes, ()) {
  const PolycubeCase c = *polycube_cases();
  const Analysed a = analyse(make_case(c));
  const SheetDecomposition d(a.bc, MetricProfile::kPaper);
  holds(properties::components_partition_hexes(a.topo, a.bc));
  holds(properties::patches_have_consistent_sides(a.topo, a.bc));
  holds(properties::euler_identity_on_cell_complexes(a.topo, a.bc));
  holds(properties::singular_curves_are_uniform_chains(a.topo, a.sing));
  holds(properties::chords_lie_on_their_two_sheets(a.topo, a.dual));
  holds(properties::sheets_closed_or_reach_boundary(a.topo, a.dual));
  holds(properties::main_sheets_cover_and_are_irredundant(a.bc, d));
  holds(properties::matrix_symmetric_nonnegative(d));
  holds(properties::main_off_diagonal_norm_bounded(d));
}

// Relabelling vertices, hexes and corner numbering changes no count and no metric value.
RC_GTEST_PROP(StructureProperties, InvariantUnderRelabelling, ()) {
  const PolycubeCase c = *polycube_cases();
  const HexMesh m = make_case(c);
  const Analysed a = analyse(m);
  const Analysed b = analyse(relabel(m, c.seed));
  RC_ASSERT(a.sing.curve_count() == b.sing.curve_count());
  RC_ASSERT(a.bc.corner_count() == b.bc.corner_count());
  RC_ASSERT(a.bc.link_count() == b.bc.link_count());
  RC_ASSERT(a.bc.patch_count() == b.bc.patch_count());
  RC_ASSERT(a.bc.component_count() == b.bc.component_count());
  RC_ASSERT(a.dual.sheet_count() == b.dual.sheet_count());
  RC_ASSERT(a.dual.chord_count() == b.dual.chord_count());
  const SheetDecomposition da(a.bc, MetricProfile::kPaper), db(b.bc, MetricProfile::kPaper);
  RC_ASSERT(da.sheets().sheet_count() == db.sheets().sheet_count());
  RC_ASSERT(std::abs(da.main().all_metrics.frobenius - db.main().all_metrics.frobenius) < 1e-9);
}

// A rigid motion (rotation about a random axis and a translation) changes nothing of the
// structure: it depends on connectivity only.
RC_GTEST_PROP(StructureProperties, InvariantUnderRigidMotion, ()) {
  const PolycubeCase c = *polycube_cases();
  const HexMesh m = make_case(c);
  HexMesh moved = m;
  const double a = static_cast<double>(c.seed % 628) / 100.0, ca = std::cos(a), sa = std::sin(a);
  for (std::size_t v = 0; v < moved.vertex_count(); ++v) {
    const double x = m.coords[3 * v], y = m.coords[3 * v + 1], z = m.coords[3 * v + 2];
    moved.coords[3 * v] = ca * x - sa * z + 3.5;
    moved.coords[3 * v + 1] = y - 1.25;
    moved.coords[3 * v + 2] = sa * x + ca * z + 0.5;
  }
  const Analysed p = analyse(m);
  const Analysed q = analyse(moved);
  const SheetDecomposition dp(p.bc, MetricProfile::kPaper), dq(q.bc, MetricProfile::kPaper);
  RC_ASSERT(p.bc.component_count() == q.bc.component_count());
  RC_ASSERT(dp.main().main == dq.main().main);
  RC_ASSERT(dp.main().all_metrics.frobenius == dq.main().all_metrics.frobenius);
}

// Perturbing, mirroring and dicing every sheet change no base-complex count, no sheet count and
// no metric value ([Xu18]: the structure is a property of the connectivity, and dicing only
// adds parallel copies of existing sheets inside the same components).
RC_GTEST_PROP(StructureProperties, InvariantUnderPerturbMirrorAndDice, ()) {
  const PolycubeCase c = *polycube_cases();
  const HexMesh m = make_case(c);
  const Analysed base = analyse(m);
  const SheetDecomposition db(base.bc, MetricProfile::kPaper);
  for (const HexMesh& changed : {perturb(m, 0.3, c.seed), mirror(m, static_cast<int>(c.seed % 3)), dice(m, 2)}) {
    const Analysed x = analyse(changed);
    RC_ASSERT(x.bc.corner_count() == base.bc.corner_count());
    RC_ASSERT(x.bc.link_count() == base.bc.link_count());
    RC_ASSERT(x.bc.patch_count() == base.bc.patch_count());
    RC_ASSERT(x.bc.component_count() == base.bc.component_count());
    RC_ASSERT(x.sing.curve_count() == base.sing.curve_count());
    const SheetDecomposition dx(x.bc, MetricProfile::kPaper);
    RC_ASSERT(dx.sheets().sheet_count() == db.sheets().sheet_count());
    RC_ASSERT(std::abs(dx.main().all_metrics.frobenius - db.main().all_metrics.frobenius) < 1e-9);
  }
}

// Padding the whole boundary moves every boundary singularity inside: the padded mesh has no
// irregular boundary edge, and one more dual sheet (the padding layer).
RC_GTEST_PROP(StructureProperties, PaddingMovesBoundarySingularitiesInside, ()) {
  PolycubeCase c = *polycube_cases();
  c.padded = false;
  const HexMesh m = make_case(c);
  const Analysed before = analyse(m);
  const Analysed after = analyse(pad(m));
  for (EdgeId e : after.sing.irregular_edges()) RC_ASSERT(!after.topo.edge_on_boundary(e));
  RC_ASSERT(after.dual.sheet_count() == before.dual.sheet_count() + 1);
  RC_ASSERT(after.mesh.hex_count() == before.mesh.hex_count() + before.topo.boundary_face_count());
}

}  // namespace
}  // namespace hexproof
