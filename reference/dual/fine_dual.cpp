#include "reference/dual/fine_dual.h"

#include <algorithm>

#include "reference/common/manifold_precondition.h"
#include "reference/common/union_find.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using u32 = std::uint32_t;

// Union-find that also keeps the parity of each element relative to its root, to decide
// whether edge orientations can be chosen consistently (orientability of a sheet).
class ParityUnionFind {
 public:
  explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<u32>(i);
  }
  std::pair<u32, std::uint8_t> find(u32 x) {
    std::uint8_t p = 0;
    u32 r = x;
    while (parent_[r] != r) {
      p ^= parity_[r];
      r = parent_[r];
    }
    // Compress the path, keeping parities relative to the root.
    std::uint8_t q = p;
    while (parent_[x] != r) {
      const u32 next = parent_[x];
      const std::uint8_t px = parity_[x];
      parent_[x] = r;
      parity_[x] = q;
      q ^= px;
      x = next;
    }
    return {r, p};
  }
  // Records parity(a) ^ parity(b) == rel; returns false on a contradiction.
  bool unite(u32 a, u32 b, std::uint8_t rel) {
    auto [ra, pa] = find(a);
    auto [rb, pb] = find(b);
    if (ra == rb) return (pa ^ pb) == rel;
    if (rb < ra) std::swap(ra, rb);
    parent_[rb] = ra;
    parity_[rb] = pa ^ pb ^ rel;
    return true;
  }

 private:
  std::vector<u32> parent_;
  std::vector<std::uint8_t> parity_;
};

}  // namespace

// The steps of FineDual::build, one function each, in the order they run.
class FineDualBuilder {
 public:
  FineDualBuilder(const Topology& topo, const StepProgress& progress)
      : topo_(topo), progress_(progress), nh_(topo.hex_count()), ne_(topo.edge_count()), nf_(topo.face_count()) {}

  FineDual run() {
    build_classes();
    progress_.done(0.4);
    count_sheet_hexes();
    progress_.done(0.5);
    find_boundary_loops();
    progress_.done(0.65);
    find_orientability();
    progress_.done(0.8);
    walk_chords();
    progress_.done(1.0);
    return std::move(d_);
  }

 private:
  // Sheets: classes of mesh edges under "opposite in a face of the hex", one slot per hex
  // axis; chords: classes of faces under "opposite in the hex". Only the numbering: each
  // class's slot and element lists would cost 8 bytes per slot and element, and the counts and
  // first members the later steps need come from one pass each.
  void build_classes() {
    const Topology& topo = topo_;
    d_.sheet_classes_ = parallel_class_ids(ne_, 3 * nh_, [&](std::size_t slot, auto emit) {
      const HexId h(static_cast<u32>(slot / 3));
      const int axis = static_cast<int>(slot % 3);
      for (int k = 0; k < 4; ++k) emit(topo.hex_edge(h, 4 * axis + k).value);
    });
    d_.chord_classes_ = parallel_class_ids(nf_, 3 * nh_, [&](std::size_t slot, auto emit) {
      const HexId h(static_cast<u32>(slot / 3));
      const int axis = static_cast<int>(slot % 3);
      emit(topo.hex_face(h, 2 * axis).value);
      emit(topo.hex_face(h, 2 * axis + 1).value);
    });
  }

  // Each sheet's edges, slots and distinct hexes, and the hexes it crosses two or three times.
  void count_sheet_hexes() {
    FineDual& d = d_;
    const u32 ns = d.sheet_classes_.class_count;
    d.sheets_.resize(ns);
    for (const u32 s : d.sheet_classes_.class_of_element) {
      if (s != ParallelClasses::kNone) ++d.sheets_[s].edge_count;
    }
    for (const u32 s : d.sheet_classes_.class_of_slot) {
      if (s != ParallelClasses::kNone) ++d.sheets_[s].slot_count;
    }
    d.sheet_hexes_ = Csr<HexId>::build(ns, [&](auto emit) {
      for (u32 h = 0; h < nh_; ++h) {
        const u32* slot = &d.sheet_classes_.class_of_slot[3 * h];
        for (int a = 0; a < 3; ++a) {
          bool first = true;
          for (int b = 0; b < a; ++b) first = first && slot[b] != slot[a];
          if (first) emit(slot[a], HexId(h));
        }
      }
    });
    for (u32 h = 0; h < nh_; ++h) {
      const u32* slot = &d.sheet_classes_.class_of_slot[3 * h];
      if (slot[0] == slot[1] && slot[1] == slot[2]) {
        ++d.sheets_[slot[0]].hexes_crossed_three_times;
      } else {
        for (int a = 0; a < 3; ++a) {
          if (slot[a] == slot[(a + 1) % 3]) ++d.sheets_[slot[a]].hexes_crossed_twice;
        }
      }
    }
    for (u32 s = 0; s < ns; ++s) d.sheets_[s].hex_count = static_cast<u32>(d.sheet_hexes_[s].size());
  }

  // Dual-surface edges (one per opposite pair of sheet edges in a face), the loops each sheet
  // draws on the boundary, and so whether it is closed.
  void find_boundary_loops() {
    FineDual& d = d_;
    const Topology& topo = topo_;
    const u32 ns = d.sheet_classes_.class_count;
    dual_edges_.assign(ns, 0);
    UnionFind loops(ne_);
    for (u32 f = 0; f < nf_; ++f) {
      const auto edges = topo.face_edges(FaceId(f));
      for (int k = 0; k < 2; ++k) {
        ++dual_edges_[d.sheet_classes_.class_of_element[edges[k].value]];
        if (topo.face_on_boundary(FaceId(f))) loops.unite(edges[k].value, edges[k + 2].value);
      }
    }
    std::vector<std::uint8_t> loop_root_seen(ne_, 0);
    for (u32 e = 0; e < ne_; ++e) {
      if (!topo.edge_on_boundary(EdgeId(e))) continue;
      const u32 s = d.sheet_classes_.class_of_element[e];
      d.sheets_[s].closed = false;
      const u32 r = loops.find(e);
      if (loop_root_seen[r] == 0) {
        loop_root_seen[r] = 1;
        ++d.sheets_[s].boundary_loops;
      }
    }
    for (u32 s = 0; s < ns; ++s) d.sheets_[s].closed = d.sheets_[s].boundary_loops == 0;
  }

  // Orientability (within a slot the four edges run the same way along the hex axis), then
  // each sheet's Euler characteristic and whether it is a ring.
  void find_orientability() {
    FineDual& d = d_;
    const Topology& topo = topo_;
    ParityUnionFind parity(ne_);
    for (u32 h = 0; h < nh_; ++h) {
      const auto vertices = topo.hex_vertices(HexId(h));
      for (int a = 0; a < 3; ++a) {
        std::uint8_t sign0 = 0;
        u32 e0 = 0;
        for (int k = 0; k < 4; ++k) {
          const int le = 4 * a + k;
          const std::uint8_t sign = vertices[cell::kEdgeVertices[le][0]] < vertices[cell::kEdgeVertices[le][1]];
          const u32 e = topo.hex_edge(HexId(h), le).value;
          if (k == 0) {
            sign0 = sign;
            e0 = e;
          } else if (!parity.unite(e0, e, sign0 ^ sign)) {
            d.sheets_[d.sheet_classes_.class_of_element[e0]].orientable = false;
          }
        }
      }
    }
    for (u32 s = 0; s < d.sheets_.size(); ++s) {
      DualSheet& sh = d.sheets_[s];
      sh.euler = static_cast<std::int64_t>(sh.edge_count) - dual_edges_[s] + static_cast<std::int64_t>(sh.slot_count);
      sh.ring = sh.orientable && sh.euler == 0 && sh.boundary_loops == 2;
    }
    dual_edges_ = {};
  }

  // Each chord's start: its first boundary face, or its first face when it has none (closed);
  // and its first slot. One pass over the faces and one over the slots, in increasing order.
  struct ChordStarts {
    std::vector<u32> face, slot;
    std::vector<std::uint8_t> open;
  };
  ChordStarts chord_starts() const {
    const ParallelClasses& classes = d_.chord_classes_;
    const u32 nc = classes.class_count;
    ChordStarts st{std::vector<u32>(nc, ParallelClasses::kNone), std::vector<u32>(nc, ParallelClasses::kNone),
                   std::vector<std::uint8_t>(nc, 0)};
    for (u32 f = 0; f < nf_; ++f) {
      const u32 c = classes.class_of_element[f];
      if (c == ParallelClasses::kNone || st.open[c] != 0) continue;
      const bool boundary = topo_.face_on_boundary(FaceId(f));
      if (st.face[c] == ParallelClasses::kNone || boundary) st.face[c] = f;
      st.open[c] = boundary ? 1 : 0;
    }
    for (std::size_t slot = 0; slot < classes.class_of_slot.size(); ++slot) {
      const u32 c = classes.class_of_slot[slot];
      if (c != ParallelClasses::kNone && st.slot[c] == ParallelClasses::kNone) st.slot[c] = static_cast<u32>(slot);
    }
    return st;
  }

  // Each chord walked from a boundary face (or its first face when closed), with its two sheets
  // and whether it passes through a hex twice.
  void walk_chords() {
    FineDual& d = d_;
    const Topology& topo = topo_;
    const u32 nc = d.chord_classes_.class_count;
    d.chords_.resize(nc);
    const ChordStarts starts = chord_starts();
    // The walks visit every chord slot once: 3 per hex.
    d.chord_hexes_.items.reserve(3 * nh_);
    d.chord_hexes_.offsets.reserve(std::size_t{nc} + 1);
    for (u32 c = 0; c < nc; ++c) {
      const u32 start = starts.face[c];
      const bool open = starts.open[c] != 0;
      DualChord& ch = d.chords_[c];
      ch.closed = !open;
      // Walk: enter a hex through `f`, leave through the opposite face.
      HalfFace in = topo.face_halffaces(FaceId(start))[0];
      const std::size_t limit = 3 * nh_ + 1;
      for (std::size_t step = 0; step < limit; ++step) {
        const HexId h = in.hex();
        d.chord_hexes_.push_row_item(h);
        ++ch.length;
        const FaceId out = topo.hex_face(h, cell::opposite_face(in.local()));
        const auto hfs = topo.face_halffaces(out);
        if (hfs.size() == 1) break;  // reached the boundary
        const u32 out_half = 6 * h.value + static_cast<u32>(cell::opposite_face(in.local()));
        in = hfs[0].id == out_half ? hfs[1] : hfs[0];
        if (!open && out.value == start) break;
      }
      d.chord_hexes_.close_row();
      const u32 slot0 = starts.slot[c];
      const HexId h0(slot0 / 3);
      const int axis = static_cast<int>(slot0 % 3);
      std::array<u32, 2> s = {d.sheet_classes_.class_of_slot[3 * h0.value + (axis + 1) % 3],
                              d.sheet_classes_.class_of_slot[3 * h0.value + (axis + 2) % 3]};
      if (s[1] < s[0]) std::swap(s[0], s[1]);
      ch.sheets = s;
    }
    mark_self_intersecting_chords();
  }

  // A chord passes through a hex twice when two of the hex's three chord slots are its own.
  void mark_self_intersecting_chords() {
    FineDual& d = d_;
    for (std::size_t h = 0; h < nh_; ++h) {
      const u32* slot = &d.chord_classes_.class_of_slot[3 * h];
      for (int a = 0; a < 3; ++a) {
        if (slot[a] == slot[(a + 1) % 3]) d.chords_[slot[a]].self_intersecting = true;
      }
    }
  }

  const Topology& topo_;
  const StepProgress& progress_;
  const std::size_t nh_, ne_, nf_;
  FineDual d_;
  std::vector<std::int64_t> dual_edges_;  // per sheet, from find_boundary_loops to find_orientability
};

FineDual FineDual::build(const Topology& topo, const StepProgress& progress) {
  require_manifold_topology(topo, "the fine dual");
  return FineDualBuilder(topo, progress).run();
}

}  // namespace hexproof
