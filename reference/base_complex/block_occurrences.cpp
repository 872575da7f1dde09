#include "reference/base_complex/block_occurrences.h"

#include <algorithm>
#include <span>

#include <tbb/parallel_invoke.h>

#include "reference/common/union_find.h"
#include "reference/mesh/ids.h"

using namespace hexproof::detail;

namespace hexproof::detail {
namespace {

using u32 = std::uint32_t;

// The hex across the interior face (h, lf), with that face's local index in it.
std::pair<HexId, int> across(const Topology& topo, HexId h, int lf) {
  const auto hf = topo.face_halffaces(topo.hex_face(h, lf));
  const HalfFace other = hf[0].hex() == h && hf[0].local() == lf ? hf[1] : hf[0];
  return {other.hex(), other.local()};
}

int local_edge_of(const Topology& topo, HexId h, EdgeId e) {
  for (int le = 0; le < 12; ++le) {
    if (topo.hex_edge(h, le) == e) return le;
  }
  return -1;
}

int other_face_at_edge(int le, int f) {
  return cell::kEdgeFaces[le][0] == f ? cell::kEdgeFaces[le][1] : cell::kEdgeFaces[le][0];
}

constexpr bool face_has_vertex(int f, int lv) {
  for (auto x : cell::kFaceVertices[f]) {
    if (x == lv) return true;
  }
  return false;
}

// The face of the hex perpendicular to `axis` that holds local vertex lv, by (lv, axis).
constexpr auto kCornerFaces = [] {
  std::array<std::array<std::uint8_t, 3>, 8> t{};
  for (int lv = 0; lv < 8; ++lv) {
    for (int axis = 0; axis < 3; ++axis) t[lv][axis] = static_cast<std::uint8_t>(face_has_vertex(2 * axis, lv) ? 2 * axis : 2 * axis + 1);
  }
  return t;
}();
int face_at_corner(int axis, int lv) { return kCornerFaces[lv][axis]; }

// Half-face slot of (face, k): 2 * face + k, k the position of (h, lf) among the face's uses.
u32 halfface_slot(const Topology& topo, HexId h, int lf) {
  const FaceId f = topo.hex_face(h, lf);
  const auto hf = topo.face_halffaces(f);
  return 2 * f.value + (hf[0].hex() == h && hf[0].local() == lf ? 0u : 1u);
}

struct Context {
  const Topology& topo;
  const BlockInputs& in;
  bool complex_face(HexId h, int lf) const { return in.face_in_complex[topo.hex_face(h, lf).value] != 0; }
};

// Block faces: complex half-faces joined across non-complex hex faces.
// Returns the block face of each half-face slot 2 * face + k (kNone off the complex).
std::vector<u32> find_block_faces(const Context& cx, BlockOccurrences& out) {
  const Topology& topo = cx.topo;
  const std::size_t nf = topo.face_count();
  auto slot = [&](HexId h, int lf) { return halfface_slot(topo, h, lf); };
  UnionFind uf(2 * nf);
  for (HexId h : topo.hexes()) {
    for (int lf = 0; lf < 6; ++lf) {
      if (!cx.complex_face(h, lf)) continue;
      for (int k = 0; k < 4; ++k) {
        const int le = cell::kFaceEdges[lf][k];
        const int g = other_face_at_edge(le, lf);
        if (cx.complex_face(h, g)) continue;  // the block face bends here: a block edge
        const auto [h2, g2] = across(topo, h, g);
        const int le2 = local_edge_of(topo, h2, topo.hex_edge(h, le));
        if (le2 < 0) continue;  // never on a manifold mesh: the two hexes share the face holding e
        const int lf2 = other_face_at_edge(le2, g2);
        if (cx.complex_face(h2, lf2)) uf.unite(slot(h, lf), slot(h2, lf2));
      }
    }
  }
  // In place: the union-find and a second array of 2 ids per face would be 24 bytes per hex
  // more at the base complex's peak. Non-member slots are never united.
  std::vector<u32> id_of;
  const u32 count = uf.take_dense_ids(id_of, [&](u32 s) {
    const auto hf = topo.face_halffaces(FaceId(s / 2));
    return cx.in.face_in_complex[s / 2] != 0 && (s % 2) < hf.size();
  });
  out.face_patch.assign(count, kNone);
  std::vector<u32> component_of(count, kNone);
  for (u32 s = 0; s < 2 * nf; ++s) {
    if (id_of[s] == kNone || out.face_patch[id_of[s]] != kNone) continue;
    out.face_patch[id_of[s]] = cx.in.patch_of_face[s / 2];
    component_of[id_of[s]] = cx.in.component_of_hex[topo.face_halffaces(FaceId(s / 2))[s % 2].hex().value];
  }
  out.faces = Csr<u32>::build(cx.in.component_count, [&](auto emit) {
    for (u32 b = 0; b < count; ++b) emit(component_of[b], b);
  });
  return id_of;
}

// Sorts a component's block edges by link, keeping the order of equal links (their first
// slots, which increase): the few edges of a block by insertion, a glued block's many by merge.
void sort_by_link(std::span<BlockEdge> edges) {
  auto by_link = [](const BlockEdge& a, const BlockEdge& b) { return a.link < b.link; };
  if (edges.size() > 32) {
    std::stable_sort(edges.begin(), edges.end(), by_link);
    return;
  }
  for (std::size_t i = 1; i < edges.size(); ++i) {
    const BlockEdge x = edges[i];
    std::size_t j = i;
    for (; j > 0 && by_link(x, edges[j - 1]); --j) edges[j] = edges[j - 1];
    edges[j] = x;
  }
}

// The slots (hex, local edge) of the link edges, numbered per link edge through its fan, and
// their block-edge classes. The first slot of each link edge is a sparse map, as the links
// usually are a few of the edges (a dense array would be 12 bytes per hex at the base
// complex's peak).
struct EdgeSlots {
  SparseIdMap base;
  std::vector<std::uint8_t> kind;  // kOff, or a member slot: kMember, kRoot (its class's smallest)
  static constexpr std::uint8_t kOff = 0, kMember = 1, kRoot = 2;
};

// Block edges joined: (hex, local edge) slots on links with both hex faces complex, chained
// along the link through non-complex hex faces. Needs no block face, so it runs beside them.
EdgeSlots join_block_edge_slots(const Context& cx) {
  const Topology& topo = cx.topo;
  const std::size_t ne = topo.edge_count();
  EdgeSlots out;
  u32 slots = 0;
  {
    std::vector<u32> link_edges, first_slot;
    link_edges.reserve(cx.in.link_of_edge.count());
    first_slot.reserve(cx.in.link_of_edge.count());
    for (EdgeId e : topo.edges()) {
      if (cx.in.link_of_edge[e.value] == kNone) continue;
      link_edges.push_back(e.value);
      first_slot.push_back(slots);
      slots += topo.edge_valence(e);
    }
    out.base = SparseIdMap::from_sorted(ne, link_edges, first_slot);
  }
  const SparseIdMap& base = out.base;
  auto qualifies = [&](HexId h, int le) {
    return cx.complex_face(h, cell::kEdgeFaces[le][0]) && cx.complex_face(h, cell::kEdgeFaces[le][1]);
  };
  auto slot_of = [&](EdgeId e, HexId h, int le) {
    const auto fan = topo.edge_fan(e);
    for (std::size_t i = 0; i < fan.size(); ++i) {
      if (fan[i].hex() == h && fan[i].local_edge() == le) return base[e.value] + static_cast<u32>(i);
    }
    return kNone;
  };
  UnionFind uf(slots);
  out.kind.assign(slots, EdgeSlots::kOff);
  for (EdgeId e : topo.edges()) {
    const u32 first = base[e.value];
    if (first == kNone) continue;
    const auto fan = topo.edge_fan(e);
    for (std::size_t i = 0; i < fan.size(); ++i) {
      const HexId h = fan[i].hex();
      const int le = fan[i].local_edge();
      if (!qualifies(h, le)) continue;
      out.kind[first + i] = EdgeSlots::kMember;
      for (int end = 0; end < 2; ++end) {
        const int lv = cell::kEdgeVertices[le][end];
        const int p = face_at_corner(cell::edge_axis(le), lv);
        if (cx.complex_face(h, p)) continue;  // the block edge ends here, at a block corner
        const auto [h2, p2] = across(topo, h, p);
        const std::uint32_t v = topo.hex_vertices(h)[lv];
        int le2 = -1;  // the edge of h2 at v leaving the shared face
        for (int k = 0; k < 12 && le2 < 0; ++k) {
          if (cell::edge_axis(k) != cell::face_axis(p2)) continue;
          const auto ev = cell::kEdgeVertices[k];
          if (topo.hex_vertices(h2)[ev[0]] == v || topo.hex_vertices(h2)[ev[1]] == v) le2 = k;
        }
        if (le2 < 0) continue;  // never on a manifold mesh: h2 holds v
        const EdgeId e2 = topo.hex_edge(h2, le2);
        if (cx.in.link_of_edge[e2.value] != cx.in.link_of_edge[e.value] || !qualifies(h2, le2)) continue;
        uf.unite(first + static_cast<u32>(i), slot_of(e2, h2, le2));
      }
    }
  }
  // Each class is met first at its root, its smallest slot: no record of classes done.
  for (u32 s = 0; s < slots; ++s) {
    if (out.kind[s] == EdgeSlots::kMember && uf.find(s) == s) out.kind[s] = EdgeSlots::kRoot;
  }
  return out;
}

// One block edge per class, from its root slot; per component by (link, slot). Written in
// place (a count, then a fill in slot order, then each component's few sorted by link): no
// list of records and no second grouped copy (56 bytes per block edge of fresh memory).
void find_block_edges(const Context& cx, const EdgeSlots& slots, const std::vector<u32>& block_face_of,
                      BlockOccurrences& out) {
  const Topology& topo = cx.topo;
  const std::size_t nc = cx.in.component_count;
  auto each_root = [&](auto f) {
    for (EdgeId e : topo.edges()) {
      const u32 first = slots.base[e.value];
      if (first == kNone) continue;
      const auto fan = topo.edge_fan(e);
      for (std::size_t i = 0; i < fan.size(); ++i) {
        if (slots.kind[first + i] == EdgeSlots::kRoot) f(e, fan[i]);
      }
    }
  };
  Csr<BlockEdge>& edges = out.edges;
  edges.offsets.assign(nc + 1, 0);
  each_root([&](EdgeId, FanSlot s) { ++edges.offsets[cx.in.component_of_hex[s.hex().value] + 1]; });
  for (std::size_t c = 0; c < nc; ++c) edges.offsets[c + 1] += edges.offsets[c];
  edges.items.resize(edges.offsets[nc]);
  std::vector<u32> cursor(edges.offsets.begin(), edges.offsets.end() - 1);
  each_root([&](EdgeId e, FanSlot s) {
    const HexId h = s.hex();
    const int le = s.local_edge();
    BlockEdge b;
    b.link = cx.in.link_of_edge[e.value];
    b.direction = cx.in.direction_of_slot[3 * h.value + cell::edge_axis(le)];
    for (int k = 0; k < 2; ++k) b.faces[k] = block_face_of[halfface_slot(topo, h, cell::kEdgeFaces[le][k])];
    if (b.faces[1] < b.faces[0]) std::swap(b.faces[0], b.faces[1]);
    edges.items[cursor[cx.in.component_of_hex[h.value]]++] = b;
  });
  for (std::size_t c = 0; c < nc; ++c) {
    sort_by_link(std::span<BlockEdge>(edges.items.data() + edges.offsets[c], edges.offsets[c + 1] - edges.offsets[c]));
  }
}

// Block corners: hex corners whose three hex faces are complex.
void find_block_corners(const Context& cx, BlockOccurrences& out) {
  const Topology& topo = cx.topo;
  out.corners = Csr<VertexId>::build(cx.in.component_count, [&](auto emit) {
    for (HexId h : topo.hexes()) {
      for (int lv = 0; lv < 8; ++lv) {
        bool all = true;
        for (int a = 0; a < 3 && all; ++a) all = cx.complex_face(h, face_at_corner(a, lv));
        if (all) emit(cx.in.component_of_hex[h.value], VertexId(topo.hex_vertices(h)[lv]));
      }
    }
  });
  for (std::size_t c = 0; c < out.corners.size(); ++c) {
    std::sort(out.corners.items.begin() + out.corners.offsets[c], out.corners.items.begin() + out.corners.offsets[c + 1]);
  }
}

}  // namespace

BlockOccurrences find_block_occurrences(const Topology& topo, const BlockInputs& in) {
  BlockOccurrences out;
  const Context cx{topo, in};
  // The block faces, the joined block-edge slots and the block corners read only the inputs.
  std::vector<u32> block_face_of;
  EdgeSlots slots;
  tbb::parallel_invoke([&] { block_face_of = find_block_faces(cx, out); }, [&] { slots = join_block_edge_slots(cx); },
                       [&] { find_block_corners(cx, out); });
  find_block_edges(cx, slots, block_face_of, out);
  return out;
}

}  // namespace hexproof::detail
