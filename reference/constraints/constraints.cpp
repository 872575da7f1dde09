#include "reference/constraints/constraints.h"
#include "reference/common/vec3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "reference/common/union_find.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/ids.h"
#include "reference/mesh/reference_cell.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

using namespace vec3;  // NOLINT: the small vector helpers read better unqualified

// Running min / sum / max, turned into Stats at the end.
struct Acc {
  std::uint64_t n = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity(), sum = 0;
  void add(double v) {
    if (!std::isfinite(v)) return;
    ++n;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
  }
  Stats stats() const { return n ? Stats{n, lo, sum / static_cast<double>(n), hi} : Stats{}; }
};

// Local vertex positions in the reference cube (bit d = coordinate along axis d).
constexpr std::array<std::array<int, 3>, 8> kCorner{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// kEdgeAt[b][s][t]: the local edge of direction b on side s of axis (b+1)%3 and side t of
// axis (b+2)%3.
constexpr std::array<std::array<std::array<std::uint8_t, 2>, 2>, 3> make_edge_at() {
  std::array<std::array<std::array<std::uint8_t, 2>, 2>, 3> out{};
  for (int e = 0; e < 12; ++e) {
    const int b = cell::edge_axis(e);
    const auto& p = kCorner[cell::kEdgeVertices[e][0]];
    out[b][p[(b + 1) % 3]][p[(b + 2) % 3]] = static_cast<std::uint8_t>(e);
  }
  return out;
}
constexpr auto kEdgeAt = make_edge_at();

// The 8 corner points of a hex, read once for the measures that use several of its edges.
struct HexCorners {
  std::array<Point3, 8> p;
  HexCorners(const HexMesh& mesh, HexId h) {
    const auto v = mesh.hex(h);
    for (int i = 0; i < 8; ++i) p[i] = mesh.point(VertexId(v[i]));
  }
  Vec edge(int le) const { return sub(p[cell::kEdgeVertices[le][1]], p[cell::kEdgeVertices[le][0]]); }
  double length(int le) const { return norm(edge(le)); }
  // Mean length of the four hex edges of direction a: the thickness of the layer crossing the hex.
  double thickness(int a) const {
    double t = 0;
    for (int le = 4 * a; le < 4 * a + 4; ++le) t += length(le) / 4;
    return t;
  }
  // The sum of the four edges of each direction, added in edge order.
  std::array<Vec, 3> axes() const {
    std::array<Vec, 3> out{};
    for (int le = 0; le < 12; ++le) {
      const Vec d = edge(le);
      for (int k = 0; k < 3; ++k) out[cell::edge_axis(le)][k] += d[k];
    }
    return out;
  }
};

// The other half-face of an interior face, or none (id kNone).
HalfFace across(const Topology& topo, HexId h, int local_face) {
  const auto hfs = topo.face_halffaces(topo.hex_face(h, local_face));
  if (hfs.size() != 2) return {kNone};
  return hfs[0].hex() == h && hfs[0].local() == local_face ? hfs[1] : hfs[0];
}

// The regular-edge test of the sheet regularity measure: interior edges of valence 4, boundary
// edges whose valence is the ideal one for the solid's angle there (90 -> 1, 180 -> 2, 270 -> 3).
// One flag per edge, in parallel (each edge's own byte).
std::vector<std::uint8_t> regular_edges(const HexMesh& mesh, const Topology& topo) {
  std::vector<std::uint8_t> regular(topo.edge_count(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, topo.edge_count()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e) {
      const EdgeId id(static_cast<std::uint32_t>(e));
      const std::uint32_t valence = topo.edge_valence(id);
      if (!topo.edge_on_boundary(id)) {
        regular[e] = valence == 4;
        continue;
      }
      const double interior = boundary_edge_interior_deg(mesh, topo, id);
      const long ideal = interior < 0 ? 2 : std::max(1L, std::lround(interior / 90.0));
      regular[e] = static_cast<long>(valence) == ideal;
    }
  });
  return regular;
}

void measure_surfaces(const Topology& topo, const FineDual& dual, ConstraintReport& r) {
  const BoundaryFeatures& ft = r.features;
  r.surfaces.assign(ft.surface_count, {});
  std::vector<std::uint64_t> pairs;  // (surface, sheet) and later (surface, hex)
  pairs.reserve(ft.boundary_faces.size());
  for (FaceId f : ft.boundary_faces) {
    pairs.push_back(std::uint64_t{ft.surface_of_face[f.value]} << 32 | capturing_sheet(topo, dual, f));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (std::uint64_t p : pairs) r.surfaces[p >> 32].sheets.push_back(static_cast<std::uint32_t>(p));
  for (std::uint32_t s = 0; s < ft.surface_count; ++s)
    r.surfaces[s].faces = static_cast<std::uint32_t>(ft.surface_faces[s].size());

  // Patches: faces of one surface and one capturing sheet joined across non-feature edges.
  // Transition hexes: the hexes of two such neighbouring faces with different sheets.
  // The union-find runs over boundary faces by their index in ft.boundary_faces (increasing
  // with the face id, so each class's root is still its smallest face), not over every face.
  auto index_of = [&](FaceId f) {
    return static_cast<std::uint32_t>(std::lower_bound(ft.boundary_faces.begin(), ft.boundary_faces.end(), f) -
                                      ft.boundary_faces.begin());
  };
  UnionFind patches(ft.boundary_faces.size());
  pairs.clear();
  for (std::uint32_t i = 0; i < ft.boundary_faces.size(); ++i) {
    const FaceId f = ft.boundary_faces[i];
    const std::uint32_t sheet = capturing_sheet(topo, dual, f);
    for (EdgeId e : topo.face_edges(f)) {
      if (ft.is_feature_edge[e.value]) continue;
      for (FaceId g : boundary_faces_of_edge(topo, e)) {
        if (g == f) continue;
        if (capturing_sheet(topo, dual, g) == sheet) {
          patches.unite(i, index_of(g));
        } else {
          pairs.push_back(std::uint64_t{ft.surface_of_face[f.value]} << 32 | topo.face_halffaces(f)[0].hex().value);
        }
      }
    }
  }
  for (std::uint32_t i = 0; i < ft.boundary_faces.size(); ++i) {
    if (patches.find(i) == i) ++r.surfaces[ft.surface_of_face[ft.boundary_faces[i].value]].patches;
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (std::uint64_t p : pairs) r.surfaces[p >> 32].transition_hexes.push_back(HexId(static_cast<std::uint32_t>(p)));
}

// The chord at the intersection of the sheets capturing the two sides of a feature edge, or kNone.
std::uint32_t curve_chord(const Topology& topo, const FineDual& dual, EdgeId e) {
  const auto faces = boundary_faces_of_edge(topo, e);
  std::array<std::uint32_t, 2> want{capturing_sheet(topo, dual, faces[0]), capturing_sheet(topo, dual, faces[1])};
  if (want[1] < want[0]) std::swap(want[0], want[1]);
  std::uint32_t best = kNone;
  for (FanSlot s : topo.edge_fan(e)) {
    const std::uint32_t c = dual.chord_of_slot(s.hex(), cell::edge_axis(s.local_edge()));
    if (dual.chord(c).sheets == want) best = std::min(best, c);
  }
  return best;
}

void measure_curves(const Topology& topo, const FineDual& dual, ConstraintReport& r) {
  const EdgeChains& chains = r.features.curves;
  r.curves.assign(chains.chains.size(), {});
  std::vector<std::uint32_t> seq;
  std::vector<std::uint8_t> listed(dual.chord_count(), 0);  // reset after each curve
  for (std::size_t c = 0; c < chains.chains.size(); ++c) {
    CurveCapture& out = r.curves[c];
    seq.clear();
    for (EdgeId e : chains.edges[c]) seq.push_back(curve_chord(topo, dual, e));
    const bool closed = chains.chains[c].closed;
    std::size_t runs = 0;
    for (std::size_t i = 0; i < seq.size(); ++i) {
      if (seq[i] == kNone) {
        ++out.uncaptured_edges;
        continue;
      }
      const bool starts_run = i == 0 ? !closed || seq.back() != seq[0] : seq[i - 1] != seq[i];
      if (starts_run) ++runs;
      if (!listed[seq[i]]) {
        listed[seq[i]] = 1;
        out.chords.push_back(seq[i]);
      }
    }
    for (std::uint32_t k : out.chords) listed[k] = 0;
    // A closed curve followed by one chord all the way round has no run start.
    if (runs == 0 && !out.chords.empty()) runs = 1;
    out.consecutive = runs == out.chords.size();
  }
}

// The hexes at each of `vertices` (increasing ids), each hex once and in increasing order, from
// one pass over the hexes: the topology's vertex-to-hex map may have been released after
// validation (AnalysisOptions::keep_vertex_hexes), and only these few vertices need it.
Csr<HexId> hexes_at_vertices(const Topology& topo, const std::vector<VertexId>& vertices) {
  std::vector<std::uint8_t> wanted(topo.vertex_count(), 0);
  for (VertexId v : vertices) wanted[v.value] = 1;
  // (vertex index, hex) pairs per block of hexes in parallel, joined in block order: the order
  // of one pass over the hexes.
  constexpr std::size_t kBlock = std::size_t{1} << 14;
  const std::size_t nh = topo.hex_count();
  std::vector<std::vector<std::pair<std::uint32_t, HexId>>> per_block((nh + kBlock - 1) / kBlock);
  tbb::parallel_for(std::size_t{0}, per_block.size(), [&](std::size_t b) {
    for (std::size_t h = b * kBlock; h < std::min(nh, (b + 1) * kBlock); ++h) {
      const auto corners = topo.hex_vertices(HexId(static_cast<std::uint32_t>(h)));
      for (int i = 0; i < 8; ++i) {
        if (!wanted[corners[i]] || std::find(corners.begin(), corners.begin() + i, corners[i]) != corners.begin() + i)
          continue;
        const auto at = std::lower_bound(vertices.begin(), vertices.end(), VertexId(corners[i]));
        per_block[b].emplace_back(static_cast<std::uint32_t>(at - vertices.begin()), HexId(static_cast<std::uint32_t>(h)));
      }
    }
  });
  return Csr<HexId>::build(vertices.size(), [&](auto emit) {
    for (const auto& block : per_block) {
      for (const auto& [i, h] : block) emit(i, h);
    }
  });
}

void measure_vertices(const Topology& topo, const FineDual& dual, ConstraintReport& r) {
  const BoundaryFeatures& ft = r.features;
  r.vertices.assign(ft.vertices.size(), {});
  const Csr<HexId> hexes_at = hexes_at_vertices(topo, ft.vertices);
  std::vector<std::array<std::uint32_t, 3>> triples;
  for (std::size_t i = 0; i < ft.vertices.size(); ++i) {
    VertexCapture& out = r.vertices[i];
    const VertexId v = ft.vertices[i];
    out.curves = ft.feature_valence[i];
    out.needed = out.curves >= 3 ? out.curves - 2 : 1;
    out.node = topo.vertex_on_boundary(v);
    const auto hexes = hexes_at[i];
    out.centroids = static_cast<std::uint32_t>(hexes.size());
    triples.clear();
    for (HexId h : hexes) {
      std::array<std::uint32_t, 3> t{dual.sheet_of_slot(h, 0), dual.sheet_of_slot(h, 1), dual.sheet_of_slot(h, 2)};
      std::sort(t.begin(), t.end());
      triples.push_back(t);
    }
    std::sort(triples.begin(), triples.end());
    out.sheet_triples = static_cast<std::uint32_t>(std::unique(triples.begin(), triples.end()) - triples.begin());
  }
}

// Per hex and axis a: orthogonality and keystoning of the sheet crossing it there, from its own
// corners, and its thickness along a (HexCorners::thickness, from the same edge lengths). The
// hex's 12 edge lengths and 3 axis angles are measured once (angle_deg is symmetric).
struct HexShape {
  std::array<double, 3> orthogonality, keystone, thickness;
};

HexShape hex_shape(const HexMesh& mesh, HexId h) {
  HexShape out{};
  const HexCorners corners(mesh, h);
  const auto axes = corners.axes();
  std::array<double, 3> angle_without{};  // angle_without[c]: between the two axes other than c
  for (int c = 0; c < 3; ++c) angle_without[c] = angle_deg(axes[(c + 1) % 3], axes[(c + 2) % 3]);
  std::array<double, 12> length{};
  for (int le = 0; le < 12; ++le) length[le] = corners.length(le);
  for (int a = 0; a < 3; ++a) {
    // Orthogonality: the chord crossing the sheet here against the two chords lying in it.
    double o = std::numeric_limits<double>::infinity();
    for (int b = 0; b < 3; ++b) {
      if (b == a) continue;
      const double t = angle_without[3 - a - b];
      if (t >= 0) o = std::min(o, std::min(t, 180.0 - t));
    }
    // Keystoning: in-sheet edges on the two sides of the sheet (sides of axis a), paired.
    double k = std::numeric_limits<double>::infinity();
    for (int b = 0; b < 3; ++b) {
      if (b == a) continue;
      const int c = 3 - a - b;
      for (int side = 0; side < 2; ++side) {
        std::array<int, 2> le{};
        for (int sa = 0; sa < 2; ++sa) {
          std::array<int, 3> bits{};
          bits[a] = sa;
          bits[c] = side;
          le[sa] = kEdgeAt[b][bits[(b + 1) % 3]][bits[(b + 2) % 3]];
        }
        const double l0 = length[le[0]], l1 = length[le[1]];
        if (l0 > 0 && l1 > 0) k = std::min(k, std::min(l0, l1) / std::max(l0, l1));
      }
    }
    double t = 0;  // corners.thickness(a) from the lengths above, summed in the same order
    for (int le = 4 * a; le < 4 * a + 4; ++le) t += length[le] / 4;
    out.orthogonality[a] = o;
    out.keystone[a] = k;
    out.thickness[a] = t;
  }
  return out;
}

// Runs `body(i)` for i in [begin, end) in parallel.
template <class Body>
void parallel_range(std::size_t begin, std::size_t end, Body body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) body(i);
  });
}

// The sheet measures of the hexes [begin, end) into out[h - begin] (orthogonality, keystone,
// density per axis), in two parallel passes: each hex's shape, then its density against the
// thickness of the hexes across its faces, read from the first pass when they are in the block
// (on most meshes most face neighbours are) and from their corners otherwise. `thickness` is
// the block's scratch.
void hex_sheet_measures(const HexMesh& mesh, const Topology& topo, std::size_t begin, std::size_t end,
                        std::array<double, 9>* out, std::vector<std::array<double, 3>>& thickness) {
  thickness.resize(end - begin);
  parallel_range(begin, end, [&](std::size_t i) {
    const HexShape shape = hex_shape(mesh, HexId(static_cast<std::uint32_t>(i)));
    for (int a = 0; a < 3; ++a) {
      out[i - begin][3 * a] = shape.orthogonality[a];
      out[i - begin][3 * a + 1] = shape.keystone[a];
    }
    thickness[i - begin] = shape.thickness;
  });
  auto thickness_of = [&](HexId h, int a) {
    return h.value >= begin && h.value < end ? thickness[h.value - begin][a] : HexCorners(mesh, h).thickness(a);
  };
  parallel_range(begin, end, [&](std::size_t i) {
    const HexId h(static_cast<std::uint32_t>(i));
    for (int a = 0; a < 3; ++a) {
      // Density: this layer's thickness against the next layers along the crossing chord.
      const double t0 = thickness[i - begin][a];
      double d = std::numeric_limits<double>::infinity();
      for (int lf = 2 * a; lf < 2 * a + 2; ++lf) {
        const HalfFace other = across(topo, h, lf);
        if (other.id == kNone) continue;
        const double t1 = thickness_of(other.hex(), cell::face_axis(other.local()));
        if (t0 > 0 && t1 > 0) d = std::min(d, std::min(t0, t1) / std::max(t0, t1));
      }
      out[i - begin][3 * a + 2] = d;
    }
  });
}

// Curvature across an interior face, for both of its in-face directions: the angle between
// the dual quads (normal B x C) of the two hexes, both oriented along the shared edge. A side
// without a measure holds NaN (which Acc ignores).
struct FaceCurvature {
  std::array<std::uint32_t, 2> sheet{};
  std::array<double, 2> angle{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

FaceCurvature face_curvature(const HexMesh& mesh, const Topology& topo, const FineDual& dual, FaceId f) {
  FaceCurvature out;
  const auto hfs = topo.face_halffaces(f);
  if (hfs.size() != 2) return out;
  const HexId h0 = hfs[0].hex(), h1 = hfs[1].hex();
  const int l0 = hfs[0].local(), l1 = hfs[1].local();
  const auto ax0 = hex_principal_axes(mesh, h0), ax1 = hex_principal_axes(mesh, h1);
  for (int side = 0; side < 2; ++side) {
    const int le0 = cell::kFaceEdges[l0][side];  // sides 0 and 1 have different directions
    const EdgeId e = topo.hex_edge(h0, le0);
    int le1 = -1;
    for (int k = 0; k < 4; ++k) {
      if (topo.hex_edge(h1, cell::kFaceEdges[l1][k]) == e) le1 = cell::kFaceEdges[l1][k];
    }
    if (le1 < 0) continue;
    // The edge from its smaller vertex id to its larger (Topology::edge_vertices), read from h0.
    const auto corners = topo.hex_vertices(h0);
    const std::uint32_t va = corners[cell::kEdgeVertices[le0][0]], vb = corners[cell::kEdgeVertices[le0][1]];
    const Vec along = sub(mesh.point(VertexId(std::max(va, vb))), mesh.point(VertexId(std::min(va, vb))));
    auto normal = [&](const std::array<Vec, 3>& ax, int a) {
      Vec n = cross(ax[(a + 1) % 3], ax[(a + 2) % 3]);
      if (dot(n, along) < 0) n = {-n[0], -n[1], -n[2]};
      return n;
    };
    const double t = angle_deg(normal(ax0, cell::edge_axis(le0)), normal(ax1, cell::edge_axis(le1)));
    out.sheet[side] = dual.sheet_of_edge(e);
    if (t >= 0) out.angle[side] = t;
  }
  return out;
}

// Runs `measure_block(begin, end, out)` (which fills out[0, end - begin), in parallel as it
// likes) for blocks of [0, n) and hands the results to `add(i, value)` in increasing i: the sums
// come out as a sequential loop's, whatever the thread count, and the buffers stay small on a
// large mesh. One block's adds run beside the next block's measures (two buffers), so the
// sequential adds do not leave the other threads idle.
template <class T, class MeasureBlock, class Add>
void measure_in_blocks(std::size_t n, MeasureBlock measure_block, Add add) {
  constexpr std::size_t kBlock = std::size_t{1} << 15;
  std::array<std::vector<T>, 2> buffer;
  for (auto& b : buffer) b.resize(std::min(n, kBlock));
  auto measure = [&](std::size_t begin) {
    measure_block(begin, std::min(n, begin + kBlock), buffer[(begin / kBlock) % 2].data());
  };
  auto add_block = [&](std::size_t begin) {
    const std::size_t end = std::min(n, begin + kBlock);
    const std::vector<T>& in = buffer[(begin / kBlock) % 2];
    for (std::size_t i = begin; i < end; ++i) add(i, in[i - begin]);
  };
  if (n == 0) return;
  measure(0);
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    if (begin + kBlock < n) {
      tbb::parallel_invoke([&] { add_block(begin); }, [&] { measure(begin + kBlock); });
    } else {
      add_block(begin);
    }
  }
}

void measure_sheets(const HexMesh& mesh, const Topology& topo, const FineDual& dual, ConstraintReport& r,
                    const StepProgress& progress) {
  const std::size_t ns = dual.sheet_count();
  r.sheets.assign(ns, {});
  std::vector<Acc> orth(ns), curv(ns), key(ns), dens(ns);
  for (std::uint32_t s = 0; s < ns; ++s) {
    r.sheets[s].hexes = dual.sheet(s).hex_count;
    r.sheets[s].slots = dual.sheet(s).slot_count;
  }
  std::vector<std::array<double, 3>> thickness;  // the block's, scratch of hex_sheet_measures
  measure_in_blocks<std::array<double, 9>>(
      topo.hex_count(),
      [&](std::size_t begin, std::size_t end, std::array<double, 9>* out) {
        hex_sheet_measures(mesh, topo, begin, end, out, thickness);
      },
      [&](std::size_t h, const std::array<double, 9>& m) {
        for (int a = 0; a < 3; ++a) {
          const std::uint32_t s = dual.sheet_of_slot(HexId(static_cast<std::uint32_t>(h)), a);
          orth[s].add(m[3 * a]);
          key[s].add(m[3 * a + 1]);
          dens[s].add(m[3 * a + 2]);
        }
      });
  progress.done(0.55);
  measure_in_blocks<FaceCurvature>(
      topo.face_count(),
      [&](std::size_t begin, std::size_t end, FaceCurvature* out) {
        parallel_range(begin, end, [&](std::size_t f) {
          out[f - begin] = face_curvature(mesh, topo, dual, FaceId(static_cast<std::uint32_t>(f)));
        });
      },
      [&](std::size_t, const FaceCurvature& c) {
        for (int side = 0; side < 2; ++side) {
          if (!std::isnan(c.angle[side])) curv[c.sheet[side]].add(c.angle[side]);
        }
      });
  progress.done(0.85);
  const std::vector<std::uint8_t> regular = regular_edges(mesh, topo);
  for (EdgeId e : topo.edges()) {
    SheetQuality& q = r.sheets[dual.sheet_of_edge(e)];
    ++q.edges;
    q.regular_edges += regular[e.value];
  }
  for (std::uint32_t s = 0; s < ns; ++s) {
    r.sheets[s].orthogonality = orth[s].stats();
    r.sheets[s].curvature = curv[s].stats();
    r.sheets[s].keystone = key[s].stats();
    r.sheets[s].density = dens[s].stats();
  }
}

// The doublets of the hexes [begin, end): neighbours sharing two or more faces with a hex, each
// pair from its smaller hex.
void hex_doublets(const Topology& topo, std::size_t begin, std::size_t end, std::vector<HexDoublet>& out) {
  for (std::size_t h = begin; h < end; ++h) {
    const HexId hi(static_cast<std::uint32_t>(h));
    // Neighbours with a larger id, kNone where there is none; six entries, sorted in place.
    std::array<std::uint32_t, 6> nb{};
    for (int lf = 0; lf < 6; ++lf) {
      const HalfFace o = across(topo, hi, lf);
      nb[lf] = o.id != kNone && o.hex().value > hi.value ? o.hex().value : kNone;
    }
    std::sort(nb.begin(), nb.end());
    for (std::size_t i = 0; i < nb.size() && nb[i] != kNone;) {
      std::size_t j = i;
      while (j < nb.size() && nb[j] == nb[i]) ++j;
      if (j - i >= 2) out.push_back({{hi, HexId(nb[i])}, static_cast<std::uint32_t>(j - i)});
      i = j;
    }
  }
}

void find_doublets(const HexMesh& mesh, const Topology& topo, double near_deg, ConstraintReport& r) {
  // Hexes sharing two or more faces ([SJ08] Fig. 17, in 3D): blocks of hexes in parallel,
  // joined in block order (the order of one sequential pass).
  {
    constexpr std::size_t kBlock = std::size_t{1} << 14;
    const std::size_t nh = topo.hex_count();
    std::vector<std::vector<HexDoublet>> per_block((nh + kBlock - 1) / kBlock);
    tbb::parallel_for(std::size_t{0}, per_block.size(), [&](std::size_t b) {
      hex_doublets(topo, b * kBlock, std::min(nh, (b + 1) * kBlock), per_block[b]);
    });
    for (const auto& block : per_block) r.hex_doublets.insert(r.hex_doublets.end(), block.begin(), block.end());
  }
  // Boundary quads sharing two consecutive edges (the quad doublet of Fig. 17 on the surface).
  for (FaceId f : r.features.boundary_faces) {
    const auto edges = topo.face_edges(f);
    const auto verts = topo.face_vertices(f);
    auto other = [&](EdgeId e) {
      const auto g = boundary_faces_of_edge(topo, e);
      return g[0] == f ? g[1] : g[0];
    };
    for (int k = 0; k < 4; ++k) {
      const FaceId g = other(edges[k]);
      if (g.value > f.value && other(edges[(k + 1) % 4]) == g) r.face_doublets.push_back({{f, g}, verts[(k + 1) % 4]});
    }
  }
  // Near-doublets: one hex wrapping a boundary edge that is almost flat (Fig. 6c).
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    const EdgeId id(e);
    if (!topo.edge_on_boundary(id) || topo.edge_valence(id) != 1) continue;
    const double interior = boundary_edge_interior_deg(mesh, topo, id);
    if (interior >= 180.0 - near_deg) r.near_doublets.push_back({topo.edge_fan(id)[0].hex(), id, interior});
  }
  std::sort(r.near_doublets.begin(), r.near_doublets.end(), [](const NearDoublet& a, const NearDoublet& b) {
    return a.hex != b.hex ? a.hex < b.hex : a.edge < b.edge;
  });
}

}  // namespace

std::uint32_t capturing_sheet(const Topology& topo, const FineDual& dual, FaceId boundary_face) {
  const HalfFace hf = topo.face_halffaces(boundary_face)[0];
  return dual.sheet_of_slot(hf.hex(), cell::face_axis(hf.local()));
}

std::array<std::array<double, 3>, 3> hex_principal_axes(const HexMesh& mesh, HexId h) {
  return HexCorners(mesh, h).axes();
}

ConstraintReport measure_constraints(const HexMesh& mesh, const Topology& topo, const FineDual& dual,
                                     const ConstraintOptions& options) {
  if (!topo.is_manifold()) throw InvalidMeshError("constraints need a manifold mesh");
  ConstraintReport r;
  r.features = detect_features(mesh, topo, options.features);
  r.near_doublet_deg = options.near_doublet_deg < 0 ? options.features.angle_deg : options.near_doublet_deg;
  options.progress.done(0.15);
  measure_surfaces(topo, dual, r);
  measure_curves(topo, dual, r);
  measure_vertices(topo, dual, r);
  options.progress.done(0.2);
  measure_sheets(mesh, topo, dual, r, options.progress);
  find_doublets(mesh, topo, r.near_doublet_deg, r);
  options.progress.done(1.0);
  return r;
}

std::uint32_t ConstraintReport::surfaces_multi_sheet() const {
  return static_cast<std::uint32_t>(
      std::count_if(surfaces.begin(), surfaces.end(), [](const SurfaceCapture& s) { return s.sheets.size() > 1; }));
}
std::uint32_t ConstraintReport::surfaces_satisfied() const {
  return static_cast<std::uint32_t>(
      std::count_if(surfaces.begin(), surfaces.end(), [](const SurfaceCapture& s) { return s.satisfied(); }));
}
std::uint32_t ConstraintReport::curves_satisfied() const {
  return static_cast<std::uint32_t>(
      std::count_if(curves.begin(), curves.end(), [](const CurveCapture& c) { return c.satisfied(); }));
}
std::uint32_t ConstraintReport::vertices_satisfied() const {
  return static_cast<std::uint32_t>(
      std::count_if(vertices.begin(), vertices.end(), [](const VertexCapture& v) { return v.satisfied(); }));
}
bool ConstraintReport::boundary_satisfied() const {
  return surfaces_satisfied() == surfaces.size() && curves_satisfied() == curves.size() &&
         vertices_satisfied() == vertices.size();
}

std::vector<std::uint32_t> worst_sheets(const ConstraintReport& r, SheetMeasure m, std::size_t limit) {
  // Badness: larger is worse; sheets without a sample for the measure are left out.
  auto badness = [&](const SheetQuality& q, double& out) {
    switch (m) {
      case SheetMeasure::kOrthogonality:
        out = -q.orthogonality.min;
        return q.orthogonality.count > 0;
      case SheetMeasure::kCurvature:
        out = q.curvature.max;
        return q.curvature.count > 0;
      case SheetMeasure::kKeystone:
        out = -q.keystone.min;
        return q.keystone.count > 0;
      case SheetMeasure::kDensity:
        out = -q.density.min;
        return q.density.count > 0;
      case SheetMeasure::kRegularity:
        out = -q.regularity();
        return q.edges > 0;
    }
    return false;
  };
  std::vector<std::pair<double, std::uint32_t>> ranked;
  for (std::uint32_t s = 0; s < r.sheets.size(); ++s) {
    double b = 0;
    if (badness(r.sheets[s], b)) ranked.push_back({-b, s});
  }
  const std::size_t n = std::min(limit, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(n), ranked.end());
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(ranked[i].second);
  return out;
}

}  // namespace hexproof
