#include "reference/dual/fine_dual.h"

#include <algorithm>
#include <span>

#include "reference/common/manifold_precondition.h"
#include "reference/common/parity_union_find.h"
#include "reference/common/union_find.h"
#include "reference/mesh/errors.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using u32 = std::uint32_t;

// Whether local edge `le` of a hex with these corners runs from the smaller vertex id to the
// larger: the edge's orientation in the hex against its own (smaller -> larger).
std::uint8_t runs_up(std::span<const std::uint32_t, 8> corners, int le) {
  return corners[cell::kEdgeVertices[le][0]] < corners[cell::kEdgeVertices[le][1]];
}

}  // namespace

// The steps of FineDual::build, one function each, in the order they run.
class FineDualBuilder {
 public:
  FineDualBuilder(const Topology& topo, const StepProgress& progress, DualHexLists lists)
      : topo_(topo), progress_(progress), nh_(topo.hex_count()), ne_(topo.edge_count()), nf_(topo.face_count()) {
    d_.lists_ = lists;
    d_.hex_edges_ = topo.hex_edges();
    d_.hex_faces_ = topo.hex_faces();
  }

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
  // axis; chords: classes of faces under "opposite in the hex". Numbered by their smallest
  // element, as parallel_class_ids would (every edge and face lies in some hex, so every
  // element is in a slot), but in the union-find's own array and with no class per slot: a
  // slot's class is its first element's (FineDual::sheet_of_slot), so no step needs one.
  // The sheets' union-find keeps each edge's orientation relative to its class's root (within
  // a slot the four edges run the same way along the hex axis): an edge where that cannot hold
  // marks its sheet non-orientable (find_orientability), with no second union-find per edge.
  void build_classes() {
    const Topology& topo = topo_;
    {
      ParityUnionFind uf(ne_);
      for (HexId h : topo.hexes()) {
        const auto corners = topo.hex_vertices(h);
        for (int a = 0; a < 3; ++a) {
          const u32 e0 = topo.hex_edge(h, 4 * a).value;
          const std::uint8_t sign0 = runs_up(corners, 4 * a);
          for (int le = 4 * a + 1; le < 4 * a + 4; ++le) {
            if (!uf.unite(e0, topo.hex_edge(h, le).value, sign0 ^ runs_up(corners, le))) non_orientable_edges_.push_back(e0);
          }
        }
      }
      sheet_count_ = uf.take_dense_ids(d_.sheet_of_edge_);
    }
    UnionFind uf(nf_);
    for (HexId h : topo.hexes()) {
      for (int axis = 0; axis < 3; ++axis) uf.unite(topo.hex_face(h, 2 * axis).value, topo.hex_face(h, 2 * axis + 1).value);
    }
    u32 next = 0;
    uf.take_class_ids(d_.chord_of_face_, [&](u32) { return next++; });
    chord_count_ = next;
  }

  std::array<u32, 3> sheet_slots(HexId h) const {
    return {d_.sheet_of_slot(h, 0), d_.sheet_of_slot(h, 1), d_.sheet_of_slot(h, 2)};
  }

  // Each sheet's edges, slots and distinct hexes, and the hexes it crosses two or three times:
  // one pass over the hexes (and the hex lists' own when kept).
  void count_sheet_hexes() {
    FineDual& d = d_;
    const u32 ns = sheet_count_;
    d.sheets_.resize(ns);
    for (const u32 s : d.sheet_of_edge_) ++d.sheets_[s].edge_count;
    const bool lists = d.has_hex_lists();
    for (HexId h : topo_.hexes()) {
      const std::array<u32, 3> slot = sheet_slots(h);
      for (int a = 0; a < 3; ++a) {
        DualSheet& sh = d.sheets_[slot[a]];
        ++sh.slot_count;
        if (!lists && first_of_its_sheet(slot, a)) ++sh.hex_count;
      }
      if (slot[0] == slot[1] && slot[1] == slot[2]) {
        ++d.sheets_[slot[0]].hexes_crossed_three_times;
      } else {
        for (int a = 0; a < 3; ++a) {
          if (slot[a] == slot[(a + 1) % 3]) ++d.sheets_[slot[a]].hexes_crossed_twice;
        }
      }
    }
    if (!lists) return;
    // Each hex once per distinct sheet among its three slots.
    d.sheet_hexes_ = Csr<HexId>::build(ns, [&](auto emit) {
      for (HexId h : topo_.hexes()) {
        const std::array<u32, 3> slot = sheet_slots(h);
        for (int a = 0; a < 3; ++a) {
          if (first_of_its_sheet(slot, a)) emit(slot[a], h);
        }
      }
    });
    for (u32 s = 0; s < ns; ++s) d.sheets_[s].hex_count = static_cast<u32>(d.sheet_hexes_[s].size());
  }
  // Whether slot a is the first of the hex's slots on its sheet.
  static bool first_of_its_sheet(const std::array<u32, 3>& slot, int a) {
    for (int b = 0; b < a; ++b) {
      if (slot[b] == slot[a]) return false;
    }
    return true;
  }

  // Dual-surface edges (one per opposite pair of sheet edges in a face), the loops each sheet
  // draws on the boundary, and so whether it is closed. Each slot of a sheet is a quad of its
  // dual surface with 4 dual edges, and a dual edge is shared by the quads of its face's hexes
  // (2 inside, 1 on the boundary): so a sheet has (4 slots + boundary dual edges) / 2 dual
  // edges, and only the boundary faces need a visit. The loops' union-find runs over the
  // boundary edges by their index in increasing id order (every edge of a boundary face is
  // one), not over every edge.
  void find_boundary_loops() {
    FineDual& d = d_;
    const Topology& topo = topo_;
    const u32 ns = sheet_count_;
    std::vector<u32> boundary_edges;
    for (EdgeId e : topo.edges()) {
      if (topo.edge_on_boundary(e)) boundary_edges.push_back(e.value);
    }
    auto index_of = [&](EdgeId e) {
      return static_cast<u32>(std::lower_bound(boundary_edges.begin(), boundary_edges.end(), e.value) -
                              boundary_edges.begin());
    };
    dual_edges_.assign(ns, 0);
    UnionFind loops(boundary_edges.size());
    for (FaceId f : topo.faces()) {
      if (!topo.face_on_boundary(f)) continue;
      const auto edges = topo.face_edges(f);
      for (int k = 0; k < 2; ++k) {
        ++dual_edges_[d.sheet_of_edge_[edges[k].value]];
        loops.unite(index_of(edges[k]), index_of(edges[k + 2]));
      }
    }
    for (u32 s = 0; s < ns; ++s) dual_edges_[s] = (4 * std::int64_t{d.sheets_[s].slot_count} + dual_edges_[s]) / 2;
    std::vector<std::uint8_t> loop_root_seen(boundary_edges.size(), 0);
    for (u32 i = 0; i < boundary_edges.size(); ++i) {
      const u32 r = loops.find(i);
      if (loop_root_seen[r] == 0) {
        loop_root_seen[r] = 1;
        ++d.sheets_[d.sheet_of_edge_[boundary_edges[i]]].boundary_loops;
      }
    }
    for (u32 s = 0; s < ns; ++s) d.sheets_[s].closed = d.sheets_[s].boundary_loops == 0;
  }

  // Orientability (the contradictions build_classes met), then each sheet's Euler
  // characteristic and whether it is a ring.
  void find_orientability() {
    FineDual& d = d_;
    for (const u32 e : non_orientable_edges_) d.sheets_[d.sheet_of_edge_[e]].orientable = false;
    non_orientable_edges_ = {};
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
    const u32 nc = chord_count_;
    ChordStarts st{std::vector<u32>(nc, kNone), std::vector<u32>(nc, kNone),
                   std::vector<std::uint8_t>(nc, 0)};
    for (u32 f = 0; f < nf_; ++f) {
      const u32 c = d_.chord_of_face_[f];
      if (st.open[c] != 0) continue;
      const bool boundary = topo_.face_on_boundary(FaceId(f));
      if (st.face[c] == kNone || boundary) st.face[c] = f;
      st.open[c] = boundary ? 1 : 0;
    }
    for (HexId h : topo_.hexes()) {
      for (int a = 0; a < 3; ++a) {
        const u32 c = d_.chord_of_slot(h, a);
        if (st.slot[c] == kNone) st.slot[c] = 3 * h.value + static_cast<u32>(a);
      }
    }
    return st;
  }

  // Each chord walked from a boundary face (or its first face when closed), with its two sheets
  // and whether it passes through a hex twice.
  void walk_chords() {
    FineDual& d = d_;
    const Topology& topo = topo_;
    const u32 nc = chord_count_;
    d.chords_.resize(nc);
    const ChordStarts starts = chord_starts();
    const bool lists = d.has_hex_lists();
    if (lists) {  // the walks visit every chord slot once: 3 per hex
      d.chord_hexes_.items.reserve(3 * nh_);
      d.chord_hexes_.offsets.reserve(std::size_t{nc} + 1);
    }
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
        if (lists) d.chord_hexes_.push_row_item(h);
        ++ch.length;
        const FaceId out = topo.hex_face(h, cell::opposite_face(in.local()));
        const auto hfs = topo.face_halffaces(out);
        if (hfs.size() == 1) break;  // reached the boundary
        const u32 out_half = 6 * h.value + static_cast<u32>(cell::opposite_face(in.local()));
        in = hfs[0].id == out_half ? hfs[1] : hfs[0];
        if (!open && out.value == start) break;
      }
      if (lists) d.chord_hexes_.close_row();
      const u32 slot0 = starts.slot[c];
      const HexId h0(slot0 / 3);
      const int axis = static_cast<int>(slot0 % 3);
      std::array<u32, 2> s = {d.sheet_of_slot(h0, (axis + 1) % 3), d.sheet_of_slot(h0, (axis + 2) % 3)};
      if (s[1] < s[0]) std::swap(s[0], s[1]);
      ch.sheets = s;
    }
    mark_self_intersecting_chords();
  }

  // A chord passes through a hex twice when two of the hex's three chord slots are its own.
  void mark_self_intersecting_chords() {
    FineDual& d = d_;
    for (HexId h : topo_.hexes()) {
      const std::array<u32, 3> slot = {d.chord_of_slot(h, 0), d.chord_of_slot(h, 1), d.chord_of_slot(h, 2)};
      for (int a = 0; a < 3; ++a) {
        if (slot[a] == slot[(a + 1) % 3]) d.chords_[slot[a]].self_intersecting = true;
      }
    }
  }

  const Topology& topo_;
  const StepProgress& progress_;
  const std::size_t nh_, ne_, nf_;
  FineDual d_;
  u32 sheet_count_ = 0, chord_count_ = 0;
  std::vector<std::int64_t> dual_edges_;  // per sheet, from find_boundary_loops to find_orientability
  std::vector<u32> non_orientable_edges_;  // from build_classes to find_orientability
};

FineDual FineDual::build(const Topology& topo, const StepProgress& progress, DualHexLists lists) {
  require_manifold_topology(topo, "the fine dual");
  return FineDualBuilder(topo, progress, lists).run();
}

std::span<const HexId> FineDual::hex_list(const Csr<HexId>& lists, std::uint32_t row) const {
  if (!has_hex_lists()) throw InternalError("hexproof::FineDual: built without its hex lists (DualHexLists::kCountsOnly)");
  return lists[row];
}

}  // namespace hexproof
