#include "reference/base_complex/base_complex.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <tbb/parallel_invoke.h>

#include "reference/common/edge_chains.h"
#include "reference/common/manifold_precondition.h"
#include "reference/common/parallel_chunks.h"
#include "reference/common/union_find.h"
#include "reference/mesh/errors.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using u32 = std::uint32_t;

// Rows (patches, components) per parallel chunk: fixed, so the joined rows never depend on
// the thread count.
constexpr std::size_t kRowChunk = 4096;

// The faces around an edge in fan order: k on a closed fan, k + 1 on an open one.
void faces_around(const Topology& topo, EdgeId e, std::vector<u32>& out) {
  out.clear();
  const auto fan = topo.edge_fan(e);
  if (!topo.edge_fan_closed(e)) out.push_back(topo.fan_face_before(fan.front()).value);
  for (FanSlot s : fan) out.push_back(topo.fan_face_after(s).value);
}

// The face opposite face lf of hex h in the fan of 4 round its regular interior edge e (local
// edge le): the other face of h at e leads to the next hex, whose other face at e is it. Three
// lookups instead of the fan's four faces.
u32 straight_across(const Topology& topo, HexId h, int lf, int le, EdgeId e) {
  const int g = cell::kEdgeFaces[le][0] == lf ? cell::kEdgeFaces[le][1] : cell::kEdgeFaces[le][0];
  const auto hf = topo.face_halffaces(topo.hex_face(h, g));
  const HalfFace next = hf[0].hex() == h && hf[0].local() == g ? hf[1] : hf[0];
  for (const int le2 : cell::kFaceEdges[next.local()]) {
    if (topo.hex_edge(next.hex(), le2) != e) continue;
    const int g2 = next.local();
    return topo.hex_face(next.hex(), cell::kEdgeFaces[le2][0] == g2 ? cell::kEdgeFaces[le2][1] : cell::kEdgeFaces[le2][0])
        .value;
  }
  throw InternalError("base complex: a hex across a face does not hold the face's edge");
}

// Separation faces: interior faces around irregular edges, continued straight across regular
// interior edges (to the face opposite in the valence-4 fan).
std::vector<std::uint8_t> trace_separation_faces(const Topology& topo, const SingularityGraph& sing) {
  std::vector<std::uint8_t> separation(topo.face_count(), 0);
  std::vector<u32> queue, around;
  auto mark = [&](u32 f) {
    if (!separation[f] && !topo.face_on_boundary(FaceId(f))) {
      separation[f] = 1;
      queue.push_back(f);
    }
  };
  for (EdgeId e : sing.irregular_edges()) {
    faces_around(topo, e, around);
    for (u32 f : around) mark(f);
  }
  while (!queue.empty()) {
    const u32 f = queue.back();
    queue.pop_back();
    const HalfFace hf = topo.face_halffaces(FaceId(f))[0];
    for (const int le : cell::kFaceEdges[hf.local()]) {
      const EdgeId e = topo.hex_edge(hf.hex(), le);
      if (sing.edge_irregular(e) || topo.edge_on_boundary(e)) continue;
      mark(straight_across(topo, hf.hex(), hf.local(), le, e));
    }
  }
  return separation;
}

// The number of complex faces at each edge, saturating at 3 (only 0, 2 and "other" matter):
// the faces around an edge are the faces holding it, so one pass over the complex faces
// counts them, with no walk round every edge's fan.
std::vector<std::uint8_t> complex_faces_at_edges(const Topology& topo, const std::vector<std::uint8_t>& in_complex) {
  std::vector<std::uint8_t> count(topo.edge_count(), 0);
  for (FaceId f : topo.faces()) {
    if (!in_complex[f.value]) continue;
    for (EdgeId e : topo.face_edges(f)) count[e.value] = static_cast<std::uint8_t>(std::min(count[e.value] + 1, 3));
  }
  return count;
}

// Complex edges: irregular edges, and edges around which the number of complex faces is
// neither 0 nor 2.
std::vector<EdgeId> find_complex_edges(const Topology& topo, const SingularityGraph& sing,
                                       const std::vector<std::uint8_t>& complex_faces_at) {
  std::vector<EdgeId> complex_edges;
  for (EdgeId e : topo.edges()) {
    const std::uint8_t n = complex_faces_at[e.value];
    if (sing.edge_irregular(e) || (n != 0 && n != 2)) complex_edges.push_back(e);
  }
  return complex_edges;
}

}  // namespace

const char* component_kind_name(ComponentKind k) {
  switch (k) {
    case ComponentKind::kCube:
      return "cube";
    case ComponentKind::kRing:
      return "ring";
    case ComponentKind::kOther:
      return "other";
  }
  return "other";
}

BaseComplex BaseComplex::build(const Topology& topo, const SingularityGraph& sing) {
  require_manifold_topology(topo, "the base complex");
  if (sing.edge_count() != topo.edge_count() || sing.vertex_count() != topo.vertex_count())
    throw UsageError("the base complex: the singularity graph was built from another topology");
  BaseComplex bc;
  const std::vector<std::uint8_t> in_complex = bc.find_complex_faces(topo, sing);
  std::vector<std::uint8_t> complex_faces_at = complex_faces_at_edges(topo, in_complex);
  const std::vector<EdgeId> complex_edges = find_complex_edges(topo, sing, complex_faces_at);
  bc.find_corners(topo, sing, complex_edges);
  bc.trace_links(topo, complex_edges);
  bc.find_components(topo, in_complex);
  bc.find_patches(topo, in_complex, complex_faces_at);
  complex_faces_at = {};
  bc.find_directions(topo, in_complex);
  // The block occurrences read only the maps built so far; the indexes below write other
  // members (patch sides and links, corner counts, direction links), so the two run at once.
  const BlockInputs in{in_complex,           bc.link_of_edge_,      bc.patch_of_face_,
                       bc.component_of_hex_, bc.direction_of_slot_, bc.components_.size()};
  tbb::parallel_invoke([&] { bc.blocks_ = find_block_occurrences(topo, in); },
                       [&] {
                         bc.find_patch_sides(topo);
                         bc.index_patch_and_component_links(topo);
                         bc.count_component_corners(topo);
                         bc.index_direction_links(topo);
                       });
  bc.classify_components();
  return bc;
}

// Complex faces: separation faces plus boundary faces (one flag per face).
std::vector<std::uint8_t> BaseComplex::find_complex_faces(const Topology& topo, const SingularityGraph& sing) {
  separation_ = trace_separation_faces(topo, sing);
  std::vector<std::uint8_t> in_complex(topo.face_count(), 0);
  for (FaceId f : topo.faces()) {
    in_complex[f.value] = separation_[f.value] || topo.face_on_boundary(f);
    separation_face_count_ += separation_[f.value];
  }
  return in_complex;
}

// Corners: singular vertices and vertices with a number of complex edges other than 0 or 2.
// No bend rule is needed: two complex edges sharing a face always bring a third one
// (docs/definitions.md, "Base complex").
void BaseComplex::find_corners(const Topology& topo, const SingularityGraph& sing,
                               std::span<const EdgeId> complex_edges) {
  std::vector<u32> complex_edges_at(topo.vertex_count(), 0);
  for (EdgeId e : complex_edges) {
    for (VertexId v : topo.edge_vertices(e)) ++complex_edges_at[v.value];
  }
  corner_.assign(topo.vertex_count(), 0);
  for (VertexId v : topo.vertices()) {
    const u32 n = complex_edges_at[v.value];
    if (sing.vertex_singular(v) || (n != 0 && n != 2)) {
      corner_[v.value] = 1;
      corners_.push_back(v);
    }
  }
}

// Links: chains of complex edges through non-corner vertices.
void BaseComplex::trace_links(const Topology& topo, const std::vector<EdgeId>& complex_edges) {
  EdgeChains chains = trace_edge_chains(topo, complex_edges, corner_);
  links_.reserve(chains.chains.size());
  for (const EdgeChain& c : chains.chains) links_.push_back({c.closed, c.front, c.back});
  link_of_edge_ = SparseIdMap::from_dense(chains.chain_of_edge);
  link_edges_ = std::move(chains.edges);
}

// Components: hexes joined across faces outside the complex.
void BaseComplex::find_components(const Topology& topo, const std::vector<std::uint8_t>& in_complex) {
  const std::size_t nh = topo.hex_count();
  UnionFind uf(nh);
  for (FaceId f : topo.faces()) {
    if (in_complex[f.value] || topo.face_use_count(f) != 2) continue;
    const auto hf = topo.face_halffaces(f);
    uf.unite(hf[0].hex().value, hf[1].hex().value);
  }
  const u32 count = uf.dense_ids(component_of_hex_, [](u32) { return true; });
  components_.resize(count);
  component_hexes_ = Csr<HexId>::build(count, [&](auto emit) {
    for (HexId h : topo.hexes()) emit(component_of_hex_[h.value], h);
  });
}

// Patches: complex faces joined across edges outside the complex (only edges with two or more
// complex faces join any).
void BaseComplex::find_patches(const Topology& topo, const std::vector<std::uint8_t>& in_complex,
                               const std::vector<std::uint8_t>& complex_faces_at) {
  const std::size_t nf = topo.face_count();
  UnionFind uf(nf);
  std::vector<u32> around;
  for (EdgeId e : topo.edges()) {
    if (complex_faces_at[e.value] < 2 || link_of_edge_[e.value] != kNone) continue;
    faces_around(topo, e, around);
    u32 first = kNone;
    for (u32 f : around) {
      if (!in_complex[f]) continue;
      if (first == kNone) {
        first = f;
      } else {
        uf.unite(first, f);
      }
    }
  }
  std::vector<u32> patch_of_face;
  const u32 count = uf.dense_ids(patch_of_face, [&](u32 f) { return in_complex[f] != 0; });
  patch_faces_ = Csr<FaceId>::build(count, [&](auto emit) {
    for (FaceId f : topo.faces()) {
      if (patch_of_face[f.value] != kNone) emit(patch_of_face[f.value], f);
    }
  });
  patch_of_face_ = SparseIdMap::from_dense(patch_of_face);
}

// Patch sides, checked on every face of the patch; a patch with one component on both sides
// marks it as touching itself.
void BaseComplex::find_patch_sides(const Topology& topo) {
  const std::size_t np = patch_faces_.size();
  patch_sides_.resize(np);
  for (u32 p = 0; p < np; ++p) {
    for (std::size_t i = 0; i < patch_faces_[p].size(); ++i) {
      const auto hf = topo.face_halffaces(patch_faces_[p][i]);
      std::array<u32, 2> sides = {component_of_hex_[hf[0].hex().value],
                                  hf.size() == 2 ? component_of_hex_[hf[1].hex().value] : kBoundarySide};
      if (sides[1] < sides[0]) std::swap(sides[0], sides[1]);
      if (i == 0) {
        patch_sides_[p] = sides;
      } else if (sides != patch_sides_[p]) {
        throw InternalError("base complex: patch " + std::to_string(p) + " separates different components " +
                            "along its faces");
      }
    }
    if (patch_sides_[p][0] == patch_sides_[p][1]) components_[patch_sides_[p][0]].touches_itself = true;
  }
}

// Patch -> links, component -> patches, component -> links; the link rows per chunk of
// patches (components) in parallel.
void BaseComplex::index_patch_and_component_links(const Topology& topo) {
  const std::size_t np = patch_faces_.size();
  patch_links_ = parallel_unique_rows(np, kRowChunk, [&](std::size_t p, std::vector<u32>& items) {
    for (FaceId f : patch_faces_[p]) {
      for (EdgeId e : topo.face_edges(f)) {
        if (link_of_edge_[e.value] != kNone) items.push_back(link_of_edge_[e.value]);
      }
    }
  });
  const std::size_t nc = components_.size();
  component_patches_ = Csr<u32>::build(nc, [&](auto emit) {
    for (u32 p = 0; p < np; ++p) {
      const auto s = patch_sides_[p];
      emit(s[0], p);
      if (s[1] != kBoundarySide && s[1] != s[0]) emit(s[1], p);
    }
  });
  component_links_ = parallel_unique_rows(nc, kRowChunk, [&](std::size_t c, std::vector<u32>& items) {
    for (u32 p : component_patches_[c]) items.insert(items.end(), patch_links_[p].begin(), patch_links_[p].end());
  });
}

// |V_g| of each component: its distinct corner vertices.
void BaseComplex::count_component_corners(const Topology& topo) {
  std::vector<u32> stamp(topo.vertex_count(), kNone);
  for (u32 c = 0; c < components_.size(); ++c) {
    u32 count = 0;
    for (HexId h : component_hexes_[c]) {
      for (u32 v : topo.hex_vertices(h)) {
        if (corner_[v] && stamp[v] != c) {
          stamp[v] = c;
          ++count;
        }
      }
    }
    components_[c].corners = count;
  }
}

// Parameter directions: (hex, axis) slots joined across faces inside a component (the face
// normal axis and the two in-face axes), numbered per component in the union-find's own array.
void BaseComplex::find_directions(const Topology& topo, const std::vector<std::uint8_t>& in_complex) {
  const std::size_t nh = topo.hex_count();
  UnionFind uf(3 * nh);
  for (FaceId f : topo.faces()) {
    if (in_complex[f.value] || topo.face_use_count(f) != 2) continue;
    const auto hf = topo.face_halffaces(f);
    const u32 h1 = hf[0].hex().value, h2 = hf[1].hex().value;
    const int f1 = hf[0].local(), f2 = hf[1].local();
    uf.unite(3 * h1 + cell::face_axis(f1), 3 * h2 + cell::face_axis(f2));
    for (int side = 0; side < 2; ++side) {
      const int le1 = cell::kFaceEdges[f1][side];
      const EdgeId e = topo.hex_edge(HexId(h1), le1);
      for (const int le2 : cell::kFaceEdges[f2]) {  // e lies on the shared face
        if (topo.hex_edge(HexId(h2), le2) == e) uf.unite(3 * h1 + cell::edge_axis(le1), 3 * h2 + cell::edge_axis(le2));
      }
    }
  }
  // Numbered per component in increasing slot order, as a walk over each component's hexes
  // would: a class lies in one component and its root is its smallest slot, met first.
  uf.take_class_ids(direction_of_slot_, [&](u32 root) { return components_[component_of_hex_[root / 3]].directions++; });
}

// The links of each (component, direction), from the fan of each link's first edge: rows
// 3c..3c+2 per component, per chunk of components in parallel.
void BaseComplex::index_direction_links(const Topology& topo) {
  const std::size_t nc = components_.size();
  const auto parts = parallel_chunks<Csr<u32>>(nc, kRowChunk, [&](std::size_t begin, std::size_t end) {
    Csr<u32> part;
    std::array<std::vector<u32>, 3> rows;
    for (auto c = static_cast<u32>(begin); c < end; ++c) {
      for (auto& r : rows) r.clear();
      for (u32 l : component_links_[c]) {
        u32 seen_mask = 0;
        for (FanSlot s : topo.edge_fan(link_edges_[l][0])) {
          if (component_of_hex_[s.hex().value] != c) continue;
          const u32 d = direction_of_slot_[3 * s.hex().value + cell::edge_axis(s.local_edge())];
          if (d < 3 && !(seen_mask & (1u << d))) {
            seen_mask |= 1u << d;
            rows[d].push_back(l);
          }
        }
      }
      for (const auto& r : rows) {
        part.items.insert(part.items.end(), r.begin(), r.end());
        part.close_row();
      }
    }
    return part;
  });
  component_direction_links_ = join_rows(parts);
}

namespace {

// Values met at least twice in `v` (sorted), each once.
template <class T>
void push_repeated_row(Csr<T>& csr, std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] == v[i - 1] && (csr.items.size() == csr.offsets.back() || csr.items.back() != v[i])) csr.push_row_item(v[i]);
  }
  csr.close_row();
}

std::string id_list(std::span<const std::uint32_t> ids) {
  std::string s;
  for (std::uint32_t x : ids) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

}  // namespace

// What a chunk of components finds glued: rows of the four identified lists.
struct BaseComplex::Identified {
  Csr<VertexId> corners;
  Csr<u32> links, patches, loops;
};

// Kinds, from block corners and block edges (occurrences), not from distinct vertices and
// links, so that a block glued to itself is still a cube (with self_touching set). Per chunk
// of components in parallel (each writes only its own components' infos and rows).
void BaseComplex::classify_components() {
  const auto parts = parallel_chunks<Identified>(components_.size(), kRowChunk, [&](std::size_t begin, std::size_t end) {
    Identified part;
    std::vector<VertexId> corners;
    std::vector<u32> links, patches;
    for (auto c = static_cast<u32>(begin); c < end; ++c) classify_component(c, part, corners, links, patches);
    return part;
  });
  identified_corners_ = join_rows(parts, [](const Identified& p) -> const Csr<VertexId>& { return p.corners; });
  identified_links_ = join_rows(parts, [](const Identified& p) -> const Csr<u32>& { return p.links; });
  identified_patches_ = join_rows(parts, [](const Identified& p) -> const Csr<u32>& { return p.patches; });
  loop_links_ = join_rows(parts, [](const Identified& p) -> const Csr<u32>& { return p.loops; });
}

// Component c's kind, with its identified rows appended to `part` (the last row of each).
void BaseComplex::classify_component(u32 c, Identified& part, std::vector<VertexId>& corners, std::vector<u32>& links,
                                     std::vector<u32>& patches) {
  auto last_row = [](const auto& csr) { return csr[csr.size() - 1]; };
  ComponentInfo& info = components_[c];
  info.block_corners = static_cast<u32>(blocks_.corners[c].size());
  corners.assign(blocks_.corners[c].begin(), blocks_.corners[c].end());
  push_repeated_row(part.corners, corners);
  std::array<std::size_t, 3> per_direction = {0, 0, 0};
  links.clear();
  for (const BlockEdge& b : blocks_.edges[c]) {
    links.push_back(b.link);
    if (b.direction < 3) ++per_direction[b.direction];
  }
  push_repeated_row(part.links, links);
  patches.clear();
  for (u32 f : blocks_.faces[c]) patches.push_back(blocks_.face_patch[f]);
  push_repeated_row(part.patches, patches);
  for (u32 l : component_links_[c]) {
    if (link_is_loop(LinkId(l))) part.loops.push_row_item(l);
  }
  part.loops.close_row();
  const auto id_corners = last_row(part.corners);
  const auto id_links = last_row(part.links), id_patches = last_row(part.patches), loops = last_row(part.loops);
  info.self_touching =
      info.touches_itself || !id_corners.empty() || !id_links.empty() || !id_patches.empty() || !loops.empty();
  const auto [l0, l1, l2] = per_direction;
  if (info.block_corners == 8 && info.directions == 3 && l0 == 4 && l1 == 4 && l2 == 4) {
    info.kind = ComponentKind::kCube;
  } else if (info.corners == 0) {
    info.kind = ComponentKind::kRing;
  } else {
    info.kind = ComponentKind::kOther;
    info.reason = std::to_string(info.block_corners) + " block corners on " + std::to_string(info.corners) +
                  " distinct corners, " + std::to_string(info.directions) + " directions, block edges per direction " +
                  std::to_string(l0) + "/" + std::to_string(l1) + "/" + std::to_string(l2);
  }
  if (info.self_touching) {
    std::string glued = "self-touching " + std::string(component_kind_name(info.kind));
    if (!loops.empty()) glued += "; loop links " + id_list(loops);
    if (!id_links.empty()) glued += "; links met twice " + id_list(id_links);
    if (!id_patches.empty()) glued += "; patches met twice " + id_list(id_patches);
    if (!id_corners.empty()) glued += "; " + std::to_string(id_corners.size()) + " corner vertices met twice";
    info.reason = info.reason.empty() ? glued : info.reason + "; " + glued;
  }
}

CellComplexView BaseComplex::cell_view() const {
  return {components_.size(), links_.size(), patch_sides_.size(), component_direction_links_, component_patches_,
          std::cref(patch_links_), patch_sides_};
}

std::uint32_t BaseComplex::edge_direction(const Topology& topo, EdgeId e, ComponentId c) const {
  for (FanSlot s : topo.edge_fan(e)) {
    if (component_of_hex_[s.hex().value] == c.value) {
      return direction_of_slot_[3 * s.hex().value + cell::edge_axis(s.local_edge())];
    }
  }
  return kNone;
}

}  // namespace hexproof
