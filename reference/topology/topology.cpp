#include "reference/topology/topology.h"

#include <algorithm>
#include <string>

#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

using u32 = std::uint32_t;

// Counting sort of `item_count` items into buckets by key: fills offsets (keys + 1) and the
// items, made by `make(i)`, in bucket order, stable in item order. `key_of(i)` < key_count.
template <class Item, class KeyOf, class Make>
void bucket_by_key(std::size_t key_count, std::size_t item_count, KeyOf key_of, Make make, Buffer<u32>& offsets,
                   Buffer<Item>& items) {
  offsets.assign(key_count + 1, 0);
  for (std::size_t i = 0; i < item_count; ++i) ++offsets[key_of(i) + 1];
  for (std::size_t k = 0; k < key_count; ++k) offsets[k + 1] += offsets[k];
  items.resize(item_count);
  // Use offsets[k] as the cursor of bucket k, then shift back by one bucket.
  for (std::size_t i = 0; i < item_count; ++i) items[offsets[key_of(i)]++] = make(i);
  for (std::size_t k = key_count; k > 0; --k) offsets[k] = offsets[k - 1];
  offsets[0] = 0;
}

u32 min_face_vertex(const u32* hex, int f) {
  const auto& fv = cell::kFaceVertices[f];
  return std::min(std::min(hex[fv[0]], hex[fv[1]]), std::min(hex[fv[2]], hex[fv[3]]));
}

struct FaceKey {
  std::array<u32, 4> sorted;
  u32 halfface;
  auto operator<=>(const FaceKey&) const = default;
};

struct EdgeKey {
  u32 other;  // the larger endpoint
  u32 halfedge;
  auto operator<=>(const EdgeKey&) const = default;
};

std::array<u32, 4> sorted_face(const u32* hex, int f) {
  std::array<u32, 4> k{};
  for (int i = 0; i < 4; ++i) k[i] = hex[cell::kFaceVertices[f][i]];
  std::sort(k.begin(), k.end());
  return k;
}

// Orders one edge's slots into a fan. Returns false (and leaves the order alone) when the hexes
// around the edge do not form a single chain or cycle.
class FanOrderer {
 public:
  bool order(std::span<FanSlot> slots, std::span<const u32> hex_faces, std::span<const u32> hex_vertices, bool& closed,
             bool& has_free_face) {
    const std::size_t k = slots.size();
    links_.clear();
    for (std::size_t s = 0; s < k; ++s) {
      const u32 h = slots[s].hex().value;
      const int e = slots[s].local_edge();
      for (int side = 0; side < 2; ++side) {
        links_.push_back({hex_faces[6 * h + cell::kEdgeFaces[e][side]], static_cast<u32>(s), static_cast<u32>(side)});
      }
    }
    std::sort(links_.begin(), links_.end());
    partner_.assign(2 * k, kNone);
    std::size_t free_count = 0;
    u32 free_ends[2] = {kNone, kNone};
    bool ok = true;
    for (std::size_t i = 0; i < links_.size();) {
      std::size_t j = i;
      while (j < links_.size() && links_[j].face == links_[i].face) ++j;
      if (j - i == 1) {
        if (free_count < 2) free_ends[free_count] = 2 * links_[i].slot + links_[i].side;
        ++free_count;
      } else if (j - i == 2 && links_[i].slot != links_[i + 1].slot) {
        const u32 a = 2 * links_[i].slot + links_[i].side;
        const u32 b = 2 * links_[i + 1].slot + links_[i + 1].side;
        partner_[a] = b;
        partner_[b] = a;
      } else {
        ok = false;
      }
      i = j;
    }
    has_free_face = free_count > 0;
    if (!ok || (free_count != 0 && free_count != 2)) return false;

    // Start and direction: counter-clockwise about smaller->larger vertex where orientation
    // allows, so that the order is canonical.
    u32 start_side_key;  // 2*slot + side of the face we leave the start slot through
    if (free_count == 0) {
      closed = true;
      start_side_key = 2 * 0 + ccw_after_side(slots[0], hex_vertices);
    } else {
      closed = false;
      // A free face that is the `before` face of its slot starts a counter-clockwise walk.
      u32 chosen = kNone;
      for (u32 end : free_ends) {
        const u32 slot = end / 2;
        const u32 side = end % 2;
        if (side != ccw_after_side(slots[slot], hex_vertices)) {
          if (chosen == kNone || slot < chosen / 2) chosen = end;
        }
      }
      if (chosen == kNone) chosen = std::min(free_ends[0], free_ends[1]);
      start_side_key = chosen ^ 1u;
    }

    order_.clear();
    seen_.assign(k, 0);
    u32 current = start_side_key;
    u32 next = kNone;
    for (std::size_t step = 0; step < k; ++step) {
      const u32 slot = current / 2;
      if (seen_[slot]++) return false;
      order_.push_back(FanSlot{(slots[slot].packed & ~1u) | (current & 1u)});
      next = partner_[current];
      if (next == kNone) break;  // reached the other free end
      current = next ^ 1u;       // leave the neighbour through its other face
    }
    if (order_.size() != k) return false;
    // A cycle must close on the start slot's entry face; a chain must end on a free face.
    if (closed ? next != (start_side_key ^ 1u) : next != kNone) return false;
    std::copy(order_.begin(), order_.end(), slots.begin());
    return true;
  }

 private:
  static constexpr u32 kNone = 0xFFFFFFFFu;
  struct Link {
    u32 face, slot, side;
    auto operator<=>(const Link&) const = default;
  };

  // The side (0/1 of kEdgeFaces) whose face runs from the smaller to the larger vertex.
  static u32 ccw_after_side(FanSlot s, std::span<const u32> hex_vertices) {
    const int e = s.local_edge();
    const u32* hex = hex_vertices.data() + 8 * std::size_t{s.hex().value};
    const u32 a = hex[cell::kEdgeVertices[e][0]], b = hex[cell::kEdgeVertices[e][1]];
    const bool forward = a < b;
    for (u32 side = 0; side < 2; ++side) {
      if (cell::face_runs_along(cell::kEdgeFaces[e][side], e) == forward) return side;
    }
    return 0;
  }

  std::vector<Link> links_;
  std::vector<u32> partner_;
  std::vector<FanSlot> order_;
  std::vector<std::uint8_t> seen_;
};

}  // namespace

Topology Topology::build(const HexMesh& mesh) {
  const std::size_t nv = mesh.vertex_count();
  const std::size_t nh = mesh.hex_count();
  if (nh > kMaxHexes) {
    throw InvalidMeshError("mesh has " + std::to_string(nh) + " hexes; hexproof supports at most " +
                           std::to_string(kMaxHexes));
  }
  if (nv > kMaxVertices) throw InvalidMeshError("mesh has too many vertices for 32-bit ids");
  const u32* hv = mesh.hex_vertices.data();
  for (std::size_t i = 0; i < 8 * nh; ++i) {
    if (hv[i] >= nv) {
      throw InvalidMeshError("hex " + std::to_string(i / 8) + " references vertex " + std::to_string(hv[i]) +
                             " but the mesh has " + std::to_string(nv) + " vertices");
    }
  }

  Topology t;
  t.hex_vertices_ = mesh.hex_vertices;

  // Faces: bucket half-faces by their smallest vertex, sort each bucket by the full key; then
  // pack the sorted runs into two slots per face. Built first, while little else is held.
  {
    Buffer<u32> offsets, face_offsets;
    Buffer<HalfFace> items;
    bucket_by_key(
        nv, 6 * nh, [&](std::size_t hf) { return min_face_vertex(hv + 8 * (hf / 6), static_cast<int>(hf % 6)); },
        [](std::size_t hf) { return HalfFace{static_cast<u32>(hf)}; }, offsets, items);
    t.hex_faces_.resize(6 * nh);
    face_offsets.reserve(3 * nh + 8);
    std::vector<FaceKey> scratch;
    for (std::size_t v = 0; v < nv; ++v) {
      scratch.clear();
      for (u32 i = offsets[v]; i < offsets[v + 1]; ++i) {
        const u32 hf = items[i].id;
        scratch.push_back({sorted_face(hv + 8 * (hf / 6), static_cast<int>(hf % 6)), hf});
      }
      std::sort(scratch.begin(), scratch.end());
      for (std::size_t i = 0; i < scratch.size(); ++i) {
        if (i == 0 || scratch[i].sorted != scratch[i - 1].sorted)
          face_offsets.push_back(offsets[v] + static_cast<u32>(i));
        items[offsets[v] + i] = HalfFace{scratch[i].halfface};
        t.hex_faces_[scratch[i].halfface] = static_cast<u32>(face_offsets.size() - 1);
      }
    }
    face_offsets.push_back(static_cast<u32>(6 * nh));
    const std::size_t faces = face_offsets.size() - 1;
    t.face_slots_.resize(2 * faces);
    for (std::size_t f = 0; f < faces; ++f) {
      const u32 begin = face_offsets[f], uses = face_offsets[f + 1] - begin;
      HalfFace* slot = t.face_slots_.data() + 2 * f;
      if (uses <= 2) {
        slot[0] = items[begin];
        slot[1] = uses == 2 ? items[begin + 1] : HalfFace{kNoHalfFace};
      } else {
        slot[0] = HalfFace{static_cast<u32>(t.overflow_.size())};
        slot[1] = HalfFace{kOverused};
        for (u32 i = 0; i < uses; ++i) t.overflow_.push_row_item(items[begin + i]);
        t.overflow_.close_row();
      }
    }
  }
  const std::size_t nf = t.face_count();
  t.vertex_boundary_.assign(nv, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::size_t uses = t.face_use_count(FaceId(static_cast<u32>(f)));
    if (uses > 2) t.overused_faces_.push_back(FaceId(static_cast<u32>(f)));
    if (uses == 1) {
      ++t.boundary_face_count_;
      for (VertexId v : t.face_vertices(FaceId(static_cast<u32>(f)))) t.vertex_boundary_[v.value] = 1;
    }
  }

  // Vertex -> hexes, each hex once per distinct vertex, in increasing hex order.
  {
    auto distinct_at = [&](std::size_t h, int i) {
      for (int j = 0; j < i; ++j) {
        if (hv[8 * h + j] == hv[8 * h + i]) return false;
      }
      return true;
    };
    Buffer<u32>& off = t.vertex_hex_offsets_;
    off.assign(nv + 1, 0);
    for (std::size_t h = 0; h < nh; ++h) {
      for (int i = 0; i < 8; ++i) {
        if (distinct_at(h, i)) ++off[hv[8 * h + i] + 1];
      }
    }
    for (std::size_t v = 0; v < nv; ++v) off[v + 1] += off[v];
    t.vertex_hex_items_.resize(off[nv]);
    for (std::size_t h = 0; h < nh; ++h) {
      for (int i = 0; i < 8; ++i) {
        if (distinct_at(h, i)) t.vertex_hex_items_[off[hv[8 * h + i]]++] = static_cast<u32>(h);
      }
    }
    for (std::size_t v = nv; v > 0; --v) off[v] = off[v - 1];
    off[0] = 0;
  }

  // Edges: bucket half-edges by their smaller vertex, sort each bucket by the larger one. The
  // sorted buckets become the fans once ordered.
  {
    auto ends = [&](std::size_t he) {
      const u32* hex = hv + 8 * (he / 12);
      const auto& ev = cell::kEdgeVertices[he % 12];
      return std::pair{std::min(hex[ev[0]], hex[ev[1]]), std::max(hex[ev[0]], hex[ev[1]])};
    };
    Buffer<u32> offsets;
    bucket_by_key(
        nv, 12 * nh, [&](std::size_t he) { return ends(he).first; },
        [](std::size_t he) { return FanSlot{static_cast<u32>(he) * 2}; }, offsets, t.fan_items_);
    t.hex_edges_.resize(12 * nh);
    t.edge_offsets_.clear();
    t.edge_offsets_.reserve(3 * nh + 8);
    std::vector<EdgeKey> scratch;
    for (std::size_t v = 0; v < nv; ++v) {
      scratch.clear();
      for (u32 i = offsets[v]; i < offsets[v + 1]; ++i) {
        const u32 he = t.fan_items_[i].packed / 2;
        scratch.push_back({ends(he).second, he});
      }
      std::sort(scratch.begin(), scratch.end());
      for (std::size_t i = 0; i < scratch.size(); ++i) {
        if (i == 0 || scratch[i].other != scratch[i - 1].other) {
          t.edge_offsets_.push_back(offsets[v] + static_cast<u32>(i));
        }
        t.fan_items_[offsets[v] + i] = FanSlot{scratch[i].halfedge * 2};
        t.hex_edges_[scratch[i].halfedge] = static_cast<u32>(t.edge_offsets_.size() - 1);
      }
    }
    t.edge_offsets_.push_back(static_cast<u32>(12 * nh));
  }
  const std::size_t ne = t.edge_offsets_.size() - 1;
  t.edge_flags_.assign(ne, 0);
  FanOrderer orderer;
  for (std::size_t e = 0; e < ne; ++e) {
    std::span<FanSlot> slots(t.fan_items_.data() + t.edge_offsets_[e], t.fan_items_.data() + t.edge_offsets_[e + 1]);
    bool closed = false, free_face = false;
    const bool ok = orderer.order(slots, t.hex_faces_, t.hex_vertices_, closed, free_face);
    std::uint8_t flags = 0;
    if (free_face) flags |= kBoundary;
    if (!ok) {
      flags |= kNonManifold;
      t.non_manifold_edges_.push_back(EdgeId(static_cast<u32>(e)));
    } else if (closed) {
      flags |= kClosed;
    }
    t.edge_flags_[e] = flags;
  }
  return t;
}

std::array<VertexId, 4> Topology::face_vertices(FaceId f) const {
  const HalfFace hf = face_halffaces(f)[0];
  const u32* hex = hex_vertices_.data() + 8 * std::size_t{hf.hex().value};
  std::array<VertexId, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = VertexId(hex[cell::kFaceVertices[hf.local()][i]]);
  return out;
}

std::array<EdgeId, 4> Topology::face_edges(FaceId f) const {
  const HalfFace hf = face_halffaces(f)[0];
  std::array<EdgeId, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = hex_edge(hf.hex(), cell::kFaceEdges[hf.local()][i]);
  return out;
}

std::array<VertexId, 2> Topology::edge_vertices(EdgeId e) const {
  const FanSlot s = fan_items_[edge_offsets_[e.value]];
  const u32* hex = hex_vertices_.data() + 8 * std::size_t{s.hex().value};
  const u32 a = hex[cell::kEdgeVertices[s.local_edge()][0]];
  const u32 b = hex[cell::kEdgeVertices[s.local_edge()][1]];
  return {VertexId(std::min(a, b)), VertexId(std::max(a, b))};
}

std::size_t Topology::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(hex_faces_) + bytes(hex_edges_) + bytes(face_slots_) + bytes(overflow_.offsets) +
         bytes(overflow_.items) + bytes(edge_offsets_) + bytes(fan_items_) + bytes(edge_flags_) +
         bytes(vertex_hex_offsets_) + bytes(vertex_hex_items_) + bytes(vertex_boundary_) + bytes(overused_faces_) +
         bytes(non_manifold_edges_);
}

}  // namespace hexproof
