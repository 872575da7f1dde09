// RapidCheck properties of --unglue (reference/mesh/unglue.h) on random voxel sets, which touch
// along edges and at corners as they like, subdivided twice and renumbered at random: the
// result has no seam left, keeps every hex and every shared face, adds one vertex per extra fan,
// and a second pass splits nothing. The seed and case count come from RC_PARAMS.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "generators/polycube.h"
#include "generators/relabel.h"
#include "reference/mesh/seams.h"
#include "reference/mesh/star_pieces.h"
#include "reference/mesh/unglue.h"
#include "reference/topology/topology.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

// Any non-empty subset of the 3 x 3 x 2 lattice of voxels; shrinks towards fewer voxels.
std::vector<Voxel> voxel_subset(const std::vector<bool>& in) {
  std::vector<Voxel> v;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(in.size()); ++i) {
    if (in[static_cast<std::size_t>(i)]) v.push_back({i % 3, (i / 3) % 3, i / 9});
  }
  return v;
}

std::size_t shared_faces(const HexMesh& m) {
  const Topology t = Topology::build(m);
  return t.face_count() - t.boundary_face_count();
}

RC_GTEST_PROP(UnglueProperties, OpensEverySeamOfARandomPolycube, ()) {
  const auto bits = *rc::gen::container<std::vector<bool>>(18, rc::gen::arbitrary<bool>());
  const std::vector<Voxel> voxels = voxel_subset(bits);
  RC_PRE(!voxels.empty());
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  HexMesh m = relabel(make_polycube(voxels, 2), seed);
  const HexMesh before = m;
  std::size_t extra_fans = 0;
  for (auto n : detail::star_pieces(m).piece_count) extra_fans += n > 1 ? n - 1 : 0;
  const UnglueReport r = unglue(m);
  RC_ASSERT(r.new_vertices() == extra_fans);
  RC_ASSERT(m.vertex_count() == before.vertex_count() + extra_fans);
  RC_ASSERT(m.hex_count() == before.hex_count());
  RC_ASSERT(shared_faces(m) == shared_faces(before));
  RC_ASSERT(find_seams(m).empty());
  RC_ASSERT(Topology::build(m).non_manifold_edges().empty());
  for (std::size_t i = 0; i < m.hex_vertices.size(); ++i) {  // every corner keeps its point
    const std::uint32_t a = m.hex_vertices[i], b = before.hex_vertices[i];
    RC_ASSERT(m.point(VertexId(a)).x == before.point(VertexId(b)).x);
    RC_ASSERT(m.point(VertexId(a)).y == before.point(VertexId(b)).y);
    RC_ASSERT(m.point(VertexId(a)).z == before.point(VertexId(b)).z);
  }
  RC_ASSERT(unglue(m).split.empty());
}

}  // namespace
}  // namespace hexproof
