#include "reference/topology/topology.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "reference/mesh/errors.h"
#include "reference/topology/fan_orderer.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using u32 = std::uint32_t;
constexpr std::size_t kGrain = 2048;  // vertices (or edges) per parallel task

// Counting sort of the items of every hex, `Per` of them (item i is hex i / Per's i % Per-th),
// into buckets by key: fills offsets (keys + 1) and the items, made by `make(i)`, in bucket
// order, stable in item order. `keys_of(h, keys)` writes hex h's Per keys, each < key_count.
// Hex by hex, so that a key is a few instructions on the hex's row already loaded. Sequential:
// an atomic increment costs about 12 times a plain one on this machine (measured: 12 ns), more
// than counting and scattering in parallel would save.
template <std::size_t Per, class Item, class KeysOf, class Make>
void bucket_by_hex(std::size_t key_count, std::size_t hex_count, KeysOf keys_of, Make make, Buffer<u32>& offsets,
                   Buffer<Item>& items) {
  std::array<u32, Per> keys;
  offsets.assign(key_count + 1, 0);
  for (std::size_t h = 0; h < hex_count; ++h) {
    keys_of(h, keys);
    for (std::size_t j = 0; j < Per; ++j) ++offsets[keys[j] + 1];
  }
  for (std::size_t k = 0; k < key_count; ++k) offsets[k + 1] += offsets[k];
  items.resize(Per * hex_count);
  // Use offsets[k] as the cursor of bucket k, then shift back by one bucket.
  for (std::size_t h = 0; h < hex_count; ++h) {
    keys_of(h, keys);
    for (std::size_t j = 0; j < Per; ++j) items[offsets[keys[j]]++] = make(Per * h + j);
  }
  for (std::size_t k = key_count; k > 0; --k) offsets[k] = offsets[k - 1];
  offsets[0] = 0;
}

// Sorts every bucket of `items` by `key_of(item)` (a total order: each key holds its item, so
// the result does not depend on the order inside a bucket), in parallel over buckets, and
// numbers the runs of equal `run_of(key)`: run ids increase with the bucket, then with the key.
// Calls `counted(runs)` once the runs are counted, then `each_run(id, begin, end)` once per run
// (item indices). `Marks` flags an item as the first of its run in between (a spare bit), so
// the numbering pass reads the items alone, not the hexes again.
template <class Marks, class Item, class KeyOf, class RunOf, class ItemOf, class Counted, class EachRun>
void sort_and_number_runs(const Buffer<u32>& offsets, Buffer<Item>& items, KeyOf key_of, RunOf run_of, ItemOf item_of,
                          Counted counted, EachRun each_run) {
  const std::size_t buckets = offsets.size() - 1;
  Buffer<u32> first_run(buckets + 1);
  using Key = decltype(key_of(items[0]));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, buckets, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<Key> scratch;
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      scratch.clear();
      for (u32 i = offsets[v]; i < offsets[v + 1]; ++i) scratch.push_back(key_of(items[i]));
      std::sort(scratch.begin(), scratch.end());
      u32 runs = 0;
      for (std::size_t i = 0; i < scratch.size(); ++i) {
        const bool starts = i == 0 || run_of(scratch[i]) != run_of(scratch[i - 1]);
        runs += starts;
        items[offsets[v] + i] = starts ? Marks::mark(item_of(scratch[i])) : item_of(scratch[i]);
      }
      first_run[v + 1] = runs;
    }
  });
  first_run[0] = 0;
  for (std::size_t v = 0; v < buckets; ++v) first_run[v + 1] += first_run[v];
  counted(std::size_t{first_run[buckets]});
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, buckets, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      u32 id = first_run[v];
      for (u32 i = offsets[v]; i < offsets[v + 1];) {
        items[i] = Marks::unmark(items[i]);
        u32 j = i + 1;
        while (j < offsets[v + 1] && !Marks::marked(items[j])) ++j;
        each_run(id++, i, j);
        i = j;
      }
    }
  });
}

// Run-start marks: bit 31 of a half-face id (ids stay below 6 * kMaxHexes < 2^31), bit 0 of a
// fan slot (the after-side bit, still 0 before the fans are ordered).
struct HalfFaceMarks {
  static constexpr u32 kBit = 0x80000000u;
  static_assert(6 * kMaxHexes <= kBit);
  static HalfFace mark(HalfFace h) { return HalfFace{h.id | kBit}; }
  static HalfFace unmark(HalfFace h) { return HalfFace{h.id & ~kBit}; }
  static bool marked(HalfFace h) { return (h.id & kBit) != 0; }
};
struct FanSlotMarks {
  static FanSlot mark(FanSlot s) { return FanSlot{s.packed | 1u}; }
  static FanSlot unmark(FanSlot s) { return FanSlot{s.packed & ~1u}; }
  static bool marked(FanSlot s) { return (s.packed & 1u) != 0; }
};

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

// The face's four vertex ids in increasing order: a five-exchange sorting network, far cheaper
// than std::sort on four values (once per half-face).
std::array<u32, 4> sorted_face(const u32* hex, int f) {
  const auto& fv = cell::kFaceVertices[f];
  u32 a = hex[fv[0]], b = hex[fv[1]], c = hex[fv[2]], d = hex[fv[3]];
  auto exchange = [](u32& x, u32& y) {
    const u32 lo = std::min(x, y), hi = std::max(x, y);
    x = lo;
    y = hi;
  };
  exchange(a, b);
  exchange(c, d);
  exchange(a, c);
  exchange(b, d);
  exchange(b, c);
  return {a, b, c, d};
}

}  // namespace

// The steps of Topology::build, one function each, in the order they run.
class TopologyBuilder {
 public:
  TopologyBuilder(const HexMesh& mesh, const StepProgress& progress)
      : nv_(mesh.vertex_count()), nh_(mesh.hex_count()), hv_(mesh.hex_vertices.data()), progress_(progress) {
    t_.hex_vertices_ = mesh.hex_vertices;
  }

  Topology run() {
    check_ids();
    build_faces();
    progress_.done(0.45);
    build_vertex_hexes();
    progress_.done(0.55);
    build_edges();
    progress_.done(0.85);
    order_fans();
    progress_.done(1.0);
    return std::move(t_);
  }

 private:
  // Throws InvalidMeshError when the mesh exceeds the 32-bit ids or a hex names a missing vertex.
  void check_ids() const {
    if (nh_ > kMaxHexes) {
      throw InvalidMeshError("mesh has " + std::to_string(nh_) + " hexes; hexproof supports at most " +
                             std::to_string(kMaxHexes));
    }
    if (nv_ > kMaxVertices) throw InvalidMeshError("mesh has too many vertices for 32-bit ids");
    for (std::size_t i = 0; i < 8 * nh_; ++i) {
      if (hv_[i] >= nv_) {
        throw InvalidMeshError("hex " + std::to_string(i / 8) + " references vertex " + std::to_string(hv_[i]) +
                               " but the mesh has " + std::to_string(nv_) + " vertices");
      }
    }
  }

  // Faces: half-faces bucketed by their smallest vertex, each bucket sorted by the full key;
  // each run of equal vertex sets is one face, packed into two slots (or the overflow table).
  // Marks the boundary vertices on the way. Built first, while little else is held.
  void build_faces() {
    Buffer<u32> offsets;
    Buffer<HalfFace> items;
    bucket_by_hex<6>(
        nv_, nh_,
        [&](std::size_t h, std::array<u32, 6>& keys) {
          for (int f = 0; f < 6; ++f) keys[f] = min_face_vertex(hv_ + 8 * h, f);
        },
        [](std::size_t hf) { return HalfFace{static_cast<u32>(hf)}; }, offsets, items);
    progress_.done(0.15);
    t_.hex_faces_.resize(6 * nh_);
    t_.vertex_boundary_.assign(nv_, 0);
    std::atomic<std::size_t> boundary{0};
    std::mutex overused_mutex;
    std::vector<std::pair<u32, u32>> overused;  // (face, first item), sorted afterwards
    auto key_of = [&](HalfFace h) {
      return FaceKey{sorted_face(hv_ + 8 * (h.id / 6), static_cast<int>(h.id % 6)), h.id};
    };
    auto each_face = [&](u32 f, u32 begin, u32 end) {
      HalfFace* slot = t_.face_slots_.data() + 2 * std::size_t{f};
      for (u32 i = begin; i < end; ++i) t_.hex_faces_[items[i].id] = f;
      if (end - begin > 2) {
        const std::lock_guard lock(overused_mutex);
        overused.emplace_back(f, begin);
        return;
      }
      slot[0] = items[begin];
      slot[1] = end - begin == 2 ? items[begin + 1] : HalfFace{kNoHalfFace};
      if (end - begin == 1) mark_boundary_face(items[begin], boundary);
    };
    sort_and_number_runs<HalfFaceMarks>(
        offsets, items, key_of, [](const FaceKey& k) { return k.sorted; },
        [](const FaceKey& k) { return HalfFace{k.halfface}; },
        [&](std::size_t faces) { t_.face_slots_.resize(2 * faces); }, each_face);
    t_.boundary_face_count_ = boundary.load();
    std::sort(overused.begin(), overused.end());
    for (const auto& [f, begin] : overused) {
      const auto sorted = key_of(items[begin]).sorted;
      t_.face_slots_[2 * f] = HalfFace{static_cast<u32>(t_.overflow_.size())};
      t_.face_slots_[2 * f + 1] = HalfFace{kOverused};
      for (u32 i = begin; i < items.size() && key_of(items[i]).sorted == sorted; ++i)
        t_.overflow_.push_row_item(items[i]);
      t_.overflow_.close_row();
      t_.overused_faces_.push_back(FaceId(f));
    }
  }

  void mark_boundary_face(HalfFace hf, std::atomic<std::size_t>& count) {
    const u32* hex = hv_ + 8 * std::size_t{hf.hex().value};
    for (int i = 0; i < 4; ++i) {
      std::atomic_ref<std::uint8_t>(t_.vertex_boundary_[hex[cell::kFaceVertices[hf.local()][i]]])
          .store(1, std::memory_order_relaxed);
    }
    count.fetch_add(1, std::memory_order_relaxed);
  }

  // Vertex -> hexes, each hex once per distinct vertex, in increasing hex order (the sort is
  // stable).
  void build_vertex_hexes() {
    Buffer<u32>& off = t_.vertex_hex_offsets_;
    Buffer<u32>& items = t_.vertex_hex_items_;
    // A corner whose vertex appeared at an earlier corner of its hex gets key nv_: dropped.
    bucket_by_hex<8>(
        nv_ + 1, nh_,
        [&](std::size_t h, std::array<u32, 8>& keys) {
          const u32* hex = hv_ + 8 * h;
          for (int i = 0; i < 8; ++i) {
            keys[i] = hex[i];
            for (int j = 0; j < i; ++j) {
              if (hex[j] == hex[i]) keys[i] = static_cast<u32>(nv_);
            }
          }
        },
        [](std::size_t c) { return static_cast<u32>(c / 8); }, off, items);
    off.resize(nv_ + 1);
    items.resize(off[nv_]);
    if (items.size() < 8 * nh_) items.shrink_to_fit();  // repeated vertices: give back the dropped corners
  }

  // Edges: half-edges bucketed by their smaller vertex, each bucket sorted by the larger one;
  // each run is one edge, and the sorted buckets become the fans once ordered.
  void build_edges() {
    auto ends = [&](std::size_t he) {
      const u32* hex = hv_ + 8 * (he / 12);
      const auto& ev = cell::kEdgeVertices[he % 12];
      return std::pair{std::min(hex[ev[0]], hex[ev[1]]), std::max(hex[ev[0]], hex[ev[1]])};
    };
    Buffer<u32> offsets;
    bucket_by_hex<12>(
        nv_, nh_,
        [&](std::size_t h, std::array<u32, 12>& keys) {
          const u32* hex = hv_ + 8 * h;
          for (int e = 0; e < 12; ++e) keys[e] = std::min(hex[cell::kEdgeVertices[e][0]], hex[cell::kEdgeVertices[e][1]]);
        },
        [](std::size_t he) { return FanSlot{static_cast<u32>(he) * 2}; }, offsets, t_.fan_items_);
    progress_.done(0.65);
    t_.hex_edges_.resize(12 * nh_);
    auto key_of = [&](FanSlot s) { return EdgeKey{ends(s.packed / 2).second, s.packed / 2}; };
    auto each_edge = [&](u32 e, u32 begin, u32 end) {
      t_.edge_offsets_[e] = begin;
      for (u32 i = begin; i < end; ++i) t_.hex_edges_[t_.fan_items_[i].packed / 2] = e;
    };
    sort_and_number_runs<FanSlotMarks>(
        offsets, t_.fan_items_, key_of, [](const EdgeKey& k) { return k.other; },
        [](const EdgeKey& k) { return FanSlot{k.halfedge * 2}; },
        [&](std::size_t edges) {
          t_.edge_offsets_.resize(edges + 1);
          t_.edge_offsets_[edges] = static_cast<u32>(12 * nh_);
        },
        each_edge);
  }

  // Orders every edge's fan (one orderer per worker) and flags boundary, closed and
  // non-manifold edges; the non-manifold list is gathered in edge order afterwards.
  void order_fans() {
    const std::size_t ne = t_.edge_offsets_.size() - 1;
    t_.edge_flags_.resize(ne);
    tbb::enumerable_thread_specific<detail::FanOrderer> orderers;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ne, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
      detail::FanOrderer& orderer = orderers.local();
      for (std::size_t e = r.begin(); e < r.end(); ++e) {
        std::span<FanSlot> slots(t_.fan_items_.data() + t_.edge_offsets_[e],
                                 t_.fan_items_.data() + t_.edge_offsets_[e + 1]);
        bool closed = false, free_face = false;
        const bool ok = orderer.order(slots, t_.hex_faces_, t_.hex_vertices_, closed, free_face);
        std::uint8_t flags = free_face ? Topology::kBoundary : 0;
        if (!ok) {
          flags |= Topology::kNonManifold;
        } else if (closed) {
          flags |= Topology::kClosed;
        }
        t_.edge_flags_[e] = flags;
      }
    });
    for (std::size_t e = 0; e < ne; ++e) {
      if (t_.edge_flags_[e] & Topology::kNonManifold) t_.non_manifold_edges_.push_back(EdgeId(static_cast<u32>(e)));
    }
  }

  static constexpr u32 kNoHalfFace = Topology::kNoHalfFace, kOverused = Topology::kOverused;
  const std::size_t nv_, nh_;
  const u32* hv_;
  const StepProgress& progress_;
  Topology t_;
};

Topology Topology::build(const HexMesh& mesh, const StepProgress& progress) {
  return TopologyBuilder(mesh, progress).run();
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

EdgeId Topology::edge_between(VertexId a, VertexId b) const {
  if (a == b) return EdgeId::invalid();
  const std::array<VertexId, 2> want = {std::min(a, b), std::max(a, b)};
  u32 lo = 0, hi = static_cast<u32>(edge_count());
  while (lo < hi) {
    const u32 mid = lo + (hi - lo) / 2;
    if (edge_vertices(EdgeId(mid)) < want) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo < edge_count() && edge_vertices(EdgeId(lo)) == want ? EdgeId(lo) : EdgeId::invalid();
}

void Topology::release_vertex_hexes() {
  vertex_hex_offsets_ = detail::Buffer<u32>();  // not `= {}`, which would keep the capacity
  vertex_hex_items_ = detail::Buffer<u32>();
}

std::size_t Topology::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(hex_faces_) + bytes(hex_edges_) + bytes(face_slots_) + bytes(overflow_.offsets) +
         bytes(overflow_.items) + bytes(edge_offsets_) + bytes(fan_items_) + bytes(edge_flags_) +
         bytes(vertex_hex_offsets_) + bytes(vertex_hex_items_) + bytes(vertex_boundary_) + bytes(overused_faces_) +
         bytes(non_manifold_edges_);
}

}  // namespace hexproof
