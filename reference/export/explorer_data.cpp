#include "reference/export/explorer_data.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <bit>

#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/export/explorer_chord_nodes.h"
#include "reference/export/explorer_constraints.h"
#include "reference/export/explorer_fine_dual.h"
#include "reference/export/explorer_gzip.h"
#include "reference/export/explorer_hex_complex.h"
#include "reference/io/base64.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/ids.h"
#include "reference/relations/class_relations.h"
#include "reference/report/constraints_report.h"
#include "reference/report/json_stream.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"

namespace hexproof {
namespace {

static_assert(std::endian::native == std::endian::little, "the page reads the arrays as little-endian");

// Typed arrays go into the blob as little-endian 4-byte words, each array at a 4-aligned offset
// and stored byte plane by byte plane (all first bytes, then all second bytes, ...), which gzip
// packs far better than interleaved words; high planes that are all zero are left out. On top
// of that (docs/explorer.md, "Data"):
// - `delta` u32 arrays (offsets, id lists) hold each value minus the one before (mod 2^32);
// - f32 arrays are points, 3 per point: each coordinate is quantized to the frame (origin + q *
//   step, 2^16 steps over the mesh's largest extent) and stored as the zigzag of q minus the same
//   coordinate of the point before. Display precision only: the numbers the page prints come from
//   the JSON report, never from these arrays.
struct Frame {
  double origin[3] = {0, 0, 0};
  double step = 1;
};

std::int64_t quantum(double x, double origin, double step) {
  if (!std::isfinite(x)) return 0;  // an invalid mesh's non-finite vertex: drawn at the origin
  return std::llround(std::clamp((x - origin) / step, -1e9, 1e9));
}

std::uint32_t zigzag(std::int64_t d) {
  const auto v = static_cast<std::int32_t>(std::clamp<std::int64_t>(d, INT32_MIN, INT32_MAX));
  return (static_cast<std::uint32_t>(v) << 1) ^ static_cast<std::uint32_t>(v >> 31);
}

std::int64_t unzigzag(std::uint32_t u) { return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1u); }

// Arrays are encoded in blocks of this many values, side by side.
inline constexpr std::size_t kEncodeBlock = std::size_t{1} << 16;

struct Arrays {
  nlohmann::json meta = nlohmann::json::object();
  // The bytes so far: finished `segments` (`base` bytes in all, 4-aligned) then `bytes`, where
  // new arrays go. Offsets count from the first segment's start.
  std::vector<std::string> segments;
  std::size_t base = 0;
  std::string bytes;
  Frame frame;
  std::size_t first_end = 0;  // the end of the arrays the first frame draws
  void end_first_frame() { first_end = base + bytes.size(); }
  // Only the low planes that hold a set bit are stored: `planes` in the meta (0 to 4). The
  // array's value k is value(k), which is computed twice (once for the planes needed, once to
  // store), in blocks on TBB's threads when the array is long (the bytes never depend on that).
  template <class Value>
  void words(const char* name, const char* type, const char* encoding, std::size_t n, Value value) {
    const std::uint32_t all = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, kEncodeBlock), std::uint32_t{0},
        [&](const tbb::blocked_range<std::size_t>& r, std::uint32_t acc) {
          for (std::size_t i = r.begin(); i < r.end(); ++i) acc |= value(i);
          return acc;
        },
        [](std::uint32_t x, std::uint32_t y) { return x | y; });
    const std::size_t planes = (std::bit_width(all) + 7) / 8;
    bytes.resize((bytes.size() + 3) / 4 * 4, '\0');
    meta[name] = {{"type", type},         {"count", n}, {"offset", base + bytes.size()},
                  {"encoding", encoding}, {"planes", planes}};
    const std::size_t at = bytes.size();
    bytes.resize(at + planes * n);
    char* out = bytes.data() + at;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kEncodeBlock), [&](const tbb::blocked_range<std::size_t>& r) {
      // A short run of values at a time, then plane by plane (straight loops the compiler vectorizes).
      std::uint32_t run[1024];
      for (std::size_t i = r.begin(); i < r.end(); i += std::size(run)) {
        const std::size_t m = std::min(std::size(run), r.end() - i);
        for (std::size_t j = 0; j < m; ++j) run[j] = value(i + j);
        for (std::size_t b = 0; b < planes; ++b) {
          char* plane = out + b * n + i;
          for (std::size_t j = 0; j < m; ++j) plane[j] = static_cast<char>((run[j] >> (8 * b)) & 0xFFu);
        }
      }
    });
  }
  void u32(const char* name, const std::vector<std::uint32_t>& v) {
    words(name, "u32", "plain", v.size(), [&](std::size_t i) { return v[i]; });
  }
  void u32_delta(const char* name, const std::vector<std::uint32_t>& v) {
    words(name, "u32", "delta", v.size(), [&](std::size_t i) { return v[i] - (i > 0 ? v[i - 1] : 0u); });
  }
  // Lists of ids that go up and down (chains, polygons): signed differences, zigzagged; with a
  // `stride` (in the meta when not 1), each value against the one `stride` before (the same
  // corner of the hex before, for `component_corners`).
  void u32_zigzag(const char* name, const std::vector<std::uint32_t>& v, std::size_t stride = 1) {
    words(name, "u32", "zigzag", v.size(), [&](std::size_t i) {
      return zigzag(std::int64_t{v[i]} - (i >= stride ? std::int64_t{v[i - stride]} : 0));
    });
    if (stride != 1) meta[name]["stride"] = stride;
  }
  // Each coordinate against the same coordinate of the point before.
  void f32(const char* name, const std::vector<float>& v) {
    std::vector<std::int64_t> q(v.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, v.size(), kEncodeBlock), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) q[i] = quantum(v[i], frame.origin[i % 3], frame.step);
    });
    words(name, "f32", "quantized", v.size(), [&](std::size_t i) { return zigzag(q[i] - (i >= 3 ? q[i - 3] : 0)); });
  }
  // Another set's arrays after these (each still 4-aligned): the same bytes as if they had been
  // added here one by one, so sets made side by side join into a deterministic layout. The set's
  // bytes become a segment of these as they are (no copy); new arrays go after them.
  void append(Arrays&& other) {
    bytes.resize((bytes.size() + 3) / 4 * 4, '\0');
    const std::size_t shift = base + bytes.size();
    for (auto& [name, entry] : other.meta.items()) {
      entry["offset"] = entry.at("offset").get<std::size_t>() + shift;
      meta[name] = std::move(entry);
    }
    segments.push_back(std::move(bytes));
    for (std::string& segment : other.segments) segments.push_back(std::move(segment));
    base = shift + other.base;
    bytes = std::move(other.bytes);
  }
  // The finished bytes, in segments.
  std::vector<std::string> take_segments() && {
    segments.push_back(std::move(bytes));
    return std::move(segments);
  }
  void u8(const char* name, const std::vector<std::uint8_t>& v) {
    bytes.resize((bytes.size() + 3) / 4 * 4, '\0');
    meta[name] = {{"type", "u8"}, {"count", v.size()}, {"offset", base + bytes.size()}, {"encoding", "plain"}, {"planes", 1}};
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size());
  }
};

// The quantization frame: the mesh's finite bounding box, 2^16 steps over its largest side.
Frame frame_of(const HexMesh& mesh) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (VertexId v : mesh.vertices()) {
    const Point3 p = mesh.point(v);
    const double c[3] = {p.x, p.y, p.z};
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(c[k])) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
  }
  Frame f;
  double extent = 0;
  for (int k = 0; k < 3; ++k) {
    if (lo[k] > hi[k]) lo[k] = hi[k] = 0;
    f.origin[k] = lo[k];
    extent = std::max(extent, hi[k] - lo[k]);
  }
  f.step = extent > 0 && std::isfinite(extent) ? extent / 65536.0 : 1.0;
  return f;
}

void push_point(std::vector<float>& out, const Point3& p) {
  out.insert(out.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
}

// The mesh vertices the page draws (boundary and structure), renumbered densely in id order so
// the page never carries the whole vertex list.
class VertexTable {
 public:
  explicit VertexTable(std::size_t vertex_count) : index_(vertex_count, kNone) {}
  // Marks v as drawn; from several threads at once (each stores the same value).
  void mark_shared(VertexId v) { std::atomic_ref<std::uint32_t>(index_[v.value]).store(0, std::memory_order_relaxed); }
  void number() {
    std::uint32_t next = 0;
    for (std::uint32_t& i : index_)
      if (i != kNone) i = next++;
    count_ = next;
  }
  std::uint32_t operator[](VertexId v) const { return index_[v.value]; }
  std::vector<float> points(const HexMesh& mesh) const {
    std::vector<float> out;
    out.reserve(3 * std::size_t{count_});
    for (std::uint32_t v = 0; v < index_.size(); ++v)
      if (index_[v] != kNone) push_point(out, mesh.point(VertexId(v)));
    return out;
  }

 private:
  std::vector<std::uint32_t> index_;
  std::uint32_t count_ = 0;
};

std::vector<FaceId> boundary_faces(const Topology& topo) {
  std::vector<FaceId> out;
  out.reserve(topo.boundary_face_count());
  for (FaceId f : topo.faces())
    if (topo.face_on_boundary(f)) out.push_back(f);
  return out;
}

void mark_structure(const ExplorerInputs& in, VertexTable& table) {
  const Topology& topo = *in.topo;
  for (EdgeId e : in.sing->irregular_edges())
    for (VertexId v : topo.edge_vertices(e)) table.mark_shared(v);
  for (VertexId v : in.sing->singular_vertices()) table.mark_shared(v);
  // The links' vertices: when every edge is on a link (a base complex as fine as the mesh), those
  // are the hexes' vertices, marked from the hex list (the edges' ends are three loads apart);
  // otherwise link by link, in parallel blocks.
  if (in.bc->complex_edge_count() == topo.edge_count()) {
    for (HexId h : topo.hexes())
      for (std::uint32_t v : topo.hex_vertices(h)) table.mark_shared(VertexId(v));
  } else {
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(in.bc->link_count()), 4096),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      for (std::uint32_t l = r.begin(); l < r.end(); ++l)
                        for (EdgeId e : in.bc->link_edges(LinkId(l)))
                          for (VertexId v : topo.edge_vertices(e)) table.mark_shared(v);
                    });
  }
  for (VertexId v : in.bc->corners()) table.mark_shared(v);
}

// Boundary quads in face-id order, with (when analysed) their hex's component.
void add_boundary(const ExplorerInputs& in, const std::vector<FaceId>& faces, const VertexTable& table, Arrays& a) {
  std::vector<std::uint32_t> quads, component;
  quads.reserve(4 * faces.size());
  for (FaceId f : faces) {
    for (VertexId v : in.topo->face_vertices(f)) quads.push_back(table[v]);
    const HexId h = in.topo->face_halffaces(f)[0].hex();
    component.push_back(in.analysed() ? in.bc->component_of_hex(h).value : kNone);
  }
  a.u32_zigzag("boundary_quads", quads);
  a.u32("boundary_face_component", component);
}

// Base-complex links as vertex chains in walking order from the link's front (a closed link
// ends on its front again): link l's edges are its vertices k, k + 1 from `link_offsets[l] + l`
// on, so the page rebuilds the edge pairs (`link_edges`) and each link's corner ends from them.
// Base-complex links as vertex chains in walking order from the link's front (a closed link
// ends on its front again): link l's edges are its vertices k, k + 1 from `link_offsets[l] + l`
// on, so the page rebuilds the edge pairs (`link_edges`) and each link's corner ends from them.
// The offsets and closed flags go in `head` (the first frame's), the chains in `tail`; the page
// gets neither when it rebuilds the links from the components' corners (explorer_hex_complex.h).
void add_links(const Topology& topo, const BaseComplex& bc, const VertexTable& table, Arrays& head, Arrays& tail) {
  std::vector<std::uint32_t> offsets{0}, chain;
  std::vector<std::uint8_t> closed;
  offsets.reserve(bc.link_count() + 1);
  closed.reserve(bc.link_count());
  for (LinkId l : bc.links()) {
    VertexId at = bc.link(l).front;
    chain.push_back(table[at]);
    for (EdgeId e : bc.link_edges(l)) {
      const auto ends = topo.edge_vertices(e);
      at = ends[0] == at ? ends[1] : ends[0];
      chain.push_back(table[at]);
    }
    offsets.push_back(static_cast<std::uint32_t>(chain.size() - (l.value + 1)));
    closed.push_back(bc.link(l).closed ? 1 : 0);
  }
  head.u32_delta("link_offsets", offsets);
  head.u8("link_closed", closed);
  tail.u32_zigzag("link_vertices", chain);
}

// Singular curves and vertices, corners (the links: add_links).
void add_structure(const ExplorerInputs& in, const VertexTable& table, Arrays& a) {
  const SingularityGraph& sing = *in.sing;
  const BaseComplex& bc = *in.bc;
  // Singular curves as vertex chains in walking order, as the links (a closed one back to its
  // front): curve c's edge k joins chain entries curve_offsets[c] + c + k and the next one.
  std::vector<std::uint32_t> curve_offsets{0}, curve_chain;
  for (CurveId c : sing.curves()) {
    const auto vs = sing.curve_vertices(c);
    for (VertexId v : vs) curve_chain.push_back(table[v]);
    if (sing.curve(c).closed && !vs.empty()) curve_chain.push_back(table[vs[0]]);
    curve_offsets.push_back(curve_offsets.back() + static_cast<std::uint32_t>(sing.curve_edges(c).size()));
    if (curve_chain.size() != curve_offsets.back() + c.value + 1)
      throw InternalError("explorer: a singular curve's vertices out of step with its edges");
  }
  a.u32_delta("curve_offsets", curve_offsets);
  a.u32_zigzag("curve_vertices", curve_chain);
  std::vector<std::uint32_t> valence;
  std::vector<std::uint8_t> on_boundary;
  for (CurveId c : sing.curves()) {
    valence.push_back(sing.curve(c).valence);
    on_boundary.push_back(sing.curve(c).on_boundary ? 1 : 0);
  }
  a.u32("curve_valence", valence);
  a.u8("curve_on_boundary", on_boundary);
  std::vector<std::uint32_t> singular, corners;
  for (VertexId v : sing.singular_vertices()) singular.push_back(table[v]);
  for (VertexId v : bc.corners()) corners.push_back(table[v]);
  a.u32_delta("singular_vertices", singular);
  a.u32_delta("corners", corners);
}

// Centroid of each component (mean of its hexes' vertex means): the exploded view's anchors.
void add_component_centroids(const ExplorerInputs& in, Arrays& a) {
  std::vector<float> out;
  for (ComponentId c : in.bc->components()) {
    double s[3] = {0, 0, 0};
    const auto hexes = in.bc->component_hexes(c);
    for (HexId h : hexes)
      for (std::uint32_t v : in.mesh->hex(h)) {
        const Point3 p = in.mesh->point(VertexId(v));
        s[0] += p.x, s[1] += p.y, s[2] += p.z;
      }
    const double n = 8.0 * static_cast<double>(std::max<std::size_t>(hexes.size(), 1));
    push_point(out, {s[0] / n, s[1] / n, s[2] / n});
  }
  a.f32("component_centroids", out);
}

// The point of dual-surface vertex k as a `points` id when its link is closed (the link
// vertex that link_point chose; exact, it is a copy of that vertex's point), else kNone (the
// page places an open link's vertex at its arc-length midpoint, as link_point does).
std::uint32_t closed_link_vertex(const ExplorerInputs& in, const DualSurface& d, std::uint32_t k,
                                 const VertexTable& table) {
  const Link& link = in.bc->link(d.vertex_link[k]);
  if (!link.closed) return kNone;
  const auto p = d.surface.points();
  const Point3 want{p[3 * k], p[3 * k + 1], p[3 * k + 2]};
  VertexId at = link.front;
  const auto same = [&](VertexId v) {
    const Point3 q = in.mesh->point(v);
    return q.x == want.x && q.y == want.y && q.z == want.z;
  };
  if (same(at)) return table[at];
  for (EdgeId e : in.bc->link_edges(d.vertex_link[k])) {
    const auto ends = in.topo->edge_vertices(e);
    at = ends[0] == at ? ends[1] : ends[0];
    if (same(at)) return table[at];
  }
  return table[link.front];  // not reached: link_point picks one of the link's vertices
}

// Each component's links, when they are exactly the links of its dual-surface faces (every
// block of a base complex whose visits all got faces): then the page derives them and they are
// not sent. Otherwise (or for a component with no face) the lists go as arrays. `corner_links`
// holds, per component (CSR `corner_offsets`), the links of its faces' corners in any order.
void add_component_links(const BaseComplex& bc, const std::vector<std::uint32_t>& corner_offsets,
                         std::vector<std::uint32_t>& corner_links, bool derive, Arrays& a, nlohmann::json& flags) {
  std::atomic<bool> derived = derive;
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(bc.component_count()), 1024),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      for (std::uint32_t c = r.begin(); c < r.end() && derived.load(std::memory_order_relaxed); ++c) {
                        const auto first = corner_links.begin() + corner_offsets[c];
                        const auto last = corner_links.begin() + corner_offsets[c + 1];
                        std::sort(first, last);
                        const auto want = bc.component_links(ComponentId(c)).raw();
                        if (!std::equal(first, std::unique(first, last), want.begin(), want.end())) derived = false;
                      }
                    });
  flags["component_links_from_dual_faces"] = derived.load();
  if (derived) return;
  std::vector<std::uint32_t> component_link_offsets{0}, component_links;
  for (ComponentId c : bc.components()) {
    for (LinkId l : bc.component_links(c)) component_links.push_back(l.value);
    component_link_offsets.push_back(static_cast<std::uint32_t>(component_links.size()));
  }
  a.u32_delta("component_link_offsets", component_link_offsets);
  a.u32_delta("component_links", component_links);
}

// The links of every dual face's corners grouped by the face's component (a counting sort:
// CSR offsets over components, then the links), for add_component_links.
void corner_links_by_component(const DualSurfaceAnalyses& duals, std::size_t components,
                               std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& links) {
  offsets.assign(components + 1, 0);
  for (const auto& analysis : duals) {
    const DualSurface& d = analysis->dual();
    for (std::uint32_t f = 0; f < d.surface.face_count(); ++f)
      if (d.face_component[f].value < components)
        offsets[d.face_component[f].value + 1] += static_cast<std::uint32_t>(d.surface.face_vertices(f).size());
  }
  for (std::size_t c = 0; c < components; ++c) offsets[c + 1] += offsets[c];
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  links.resize(offsets.back());
  for (const auto& analysis : duals) {
    const DualSurface& d = analysis->dual();
    for (std::uint32_t f = 0; f < d.surface.face_count(); ++f) {
      const std::uint32_t c = d.face_component[f].value;
      if (c >= components) continue;
      for (std::uint32_t v : d.surface.face_vertices(f)) links[fill[c]++] = d.vertex_link[v].value;
    }
  }
}

// Every sheet's dual-surface polygons, concatenated in sheet order, as dual-vertex ids (each
// sheet's vertices after the sheet before's): the dual surfaces' arrays and the chord nodes' sides.
// `sheet_vertices` and `sheet_corners` are CSR offsets too: where each sheet's vertices and face
// corners start in the concatenation.
struct DualFaces {
  std::vector<std::uint32_t> offsets{0}, points, component, sheet_faces{0}, sheet_vertices{0}, sheet_corners{0};
  std::size_t vertex_count = 0;
};

// Sized once from the surfaces' counts, then filled surface by surface in parallel.
DualFaces dual_faces(const DualSurfaceAnalyses& duals) {
  DualFaces out;
  for (const auto& analysis : duals) {
    const DualSurface& d = analysis->dual();
    out.sheet_faces.push_back(out.sheet_faces.back() + static_cast<std::uint32_t>(d.surface.face_count()));
    out.sheet_corners.push_back(out.sheet_corners.back() + static_cast<std::uint32_t>(d.surface.faces().total()));
    out.sheet_vertices.push_back(out.sheet_vertices.back() + static_cast<std::uint32_t>(d.vertex_link.size()));
  }
  out.vertex_count = out.sheet_vertices.back();
  out.offsets.resize(std::size_t{out.sheet_faces.back()} + 1);
  out.points.resize(out.sheet_corners.back());
  out.component.resize(out.sheet_faces.back());
  tbb::parallel_for(std::size_t{0}, duals.size(), [&](std::size_t s) {
    const DualSurface& d = duals[s]->dual();
    const detail::Csr<std::uint32_t>& faces = d.surface.faces();
    const std::uint32_t vertex_base = out.sheet_vertices[s], corner_base = out.sheet_corners[s];
    const std::uint32_t face_base = out.sheet_faces[s];
    for (std::size_t i = 0; i < faces.items.size(); ++i) out.points[corner_base + i] = vertex_base + faces.items[i];
    for (std::size_t f = 0; f < d.surface.face_count(); ++f) {
      out.offsets[face_base + f + 1] = corner_base + faces.offsets[f + 1];
      out.component[face_base + f] = d.face_component[f].value;
    }
  });
  return out;
}

// The dual surface of every base-complex sheet, concatenated in sheet order. Its vertices go as
// their links (`dual_vertex_link`) and the page places them (closed links: `dual_closed_points`).
// The dual surfaces' vertices (as their links) and polygons, as the analysis has them.
void add_dual_surface_lists(const ExplorerInputs& in, const DualFaces& faces, const VertexTable& table, Arrays& a) {
  const DualSurfaceAnalyses& duals = *in.duals;
  std::vector<std::uint32_t> vertex_link(faces.vertex_count);
  std::vector<std::vector<std::uint32_t>> closed(duals.size());  // per surface
  tbb::parallel_for(std::size_t{0}, duals.size(), [&](std::size_t s) {
    const DualSurface& d = duals[s]->dual();
    for (std::uint32_t k = 0; k < d.vertex_link.size(); ++k) {
      vertex_link[faces.sheet_vertices[s] + k] = d.vertex_link[k].value;
      const std::uint32_t v = closed_link_vertex(in, d, k, table);
      if (v != kNone) closed[s].push_back(v);
    }
  });
  std::vector<std::uint32_t> closed_points;
  for (const auto& c : closed) closed_points.insert(closed_points.end(), c.begin(), c.end());
  a.u32_zigzag("dual_vertex_link", vertex_link);
  a.u32("dual_closed_points", closed_points);
  a.u32_delta("dual_face_offsets", faces.offsets);
  a.u32_zigzag("dual_face_points", faces.points);
  a.u32_zigzag("dual_face_component", faces.component);
  a.u32_delta("sheet_dual_faces", faces.sheet_faces);
}

// Each component's 8 corners (`points` ids) when the page's hex complex (explorer_hex_complex.h)
// gives back exactly the links and dual surfaces: every component one hex (component c is hex
// c), every link one edge (link l is edge l, which Topology numbers by its ends' sorted pair, as
// the page does), each link's front its lower end, and the same sheets, dual vertices and polygons.
// The cheap part of the test (before the arrays are made): the components and links.
bool base_complex_is_mesh(const Topology& topo, const BaseComplex& bc) {
  if (bc.component_count() != topo.hex_count() || bc.link_count() != topo.edge_count()) return false;
  for (ComponentId c : bc.components()) {
    const auto hexes = bc.component_hexes(c);
    if (hexes.size() != 1 || hexes[0].value != c.value) return false;
  }
  for (LinkId l : bc.links()) {
    const auto edges = bc.link_edges(l);
    if (edges.size() != 1 || edges[0].value != l.value || bc.link(l).closed) return false;
  }
  return true;
}

// Whether the page's hex complex of the mesh's own corners gives back the analysis's links (their
// ends), dual vertices and polygons. Called when base_complex_is_mesh holds. On mesh vertex ids:
// the page's `points` ids number the drawn vertices in id order, so every end that is the smaller
// of its two is so in both numberings.
bool hex_complex_matches(const Topology& topo, const BaseComplex& bc, const DualSurfaceAnalyses& duals,
                         const DualFaces& polygons) {
  const HexComplexArrays got = hex_complex_arrays(topo.hex_vertices(), topo.hex_edges(), bc.link_count());
  for (LinkId l : bc.links()) {
    if (got.link_ends[2 * l.value] != bc.link(l).front.value || got.link_ends[2 * l.value + 1] != bc.link(l).back.value)
      return false;
  }
  std::vector<std::uint32_t> vertex_link;
  vertex_link.reserve(polygons.vertex_count);
  for (const auto& analysis : duals)
    for (LinkId l : analysis->dual().vertex_link) vertex_link.push_back(l.value);
  return got.dual_vertex_link == vertex_link && got.face_offsets == polygons.offsets &&
         got.face_points == polygons.points && got.face_component == polygons.component &&
         got.sheet_faces == polygons.sheet_faces;
}

// Each component's 8 corners as `points` ids, when every one of them is drawn.
std::optional<std::vector<std::uint32_t>> component_corners(const Topology& topo, const VertexTable& table) {
  std::vector<std::uint32_t> corners(topo.hex_vertices().size());
  std::atomic<bool> drawn = true;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, corners.size(), kEncodeBlock), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      corners[i] = table[VertexId(topo.hex_vertices()[i])];
      if (corners[i] == kNone) drawn = false;
    }
  });
  if (!drawn) return std::nullopt;
  return corners;
}

// With `corners` (the page's hex complex gives them back exactly) only the corners go.
void add_dual_surfaces(const ExplorerInputs& in, const DualFaces& faces, const VertexTable& table,
                       const std::optional<std::vector<std::uint32_t>>& corners, Arrays& a, nlohmann::json& flags) {
  flags["base_complex_from_corners"] = corners.has_value();
  // The component links apart, side by side with the surfaces' arrays, and joined after them.
  Arrays component_links;
  tbb::parallel_invoke(
      [&] {
        if (corners) {
          a.u32_zigzag("component_corners", *corners, 8);
        } else {
          add_dual_surface_lists(in, faces, table, a);
        }
      },
      [&] {
        std::vector<std::uint32_t> corner_offsets, corner_links;
        corner_links_by_component(*in.duals, in.bc->component_count(), corner_offsets, corner_links);
        add_component_links(*in.bc, corner_offsets, corner_links, in.derive, component_links, flags);
      });
  a.append(std::move(component_links));
}

// The nodes of one dual surface's chord skeletons, in the order chord_skeletons numbers them
// (per chord: its 2D links, then a hub per visit that is not a plain two-link crossing), each
// as the dual-surface vertices it is made of: a 2D link's vertex chain (closed: back to its
// front), whose arc-length midpoint it is, or a hub's component's face corners, whose mean it is.
ChordNodeLists chord_nodes(const DualSurfaceAnalysis& analysis) {
  ChordNodeLists out;
  std::vector<std::uint32_t>& offsets = out.offsets;
  std::vector<std::uint32_t>& vertices = out.vertices;
  std::vector<std::uint8_t>& hub = out.hub;
  const QuadBaseComplex& q = analysis.complex();
  const QuadChords& chords = analysis.chords().sheets();
  const PolygonSurface& surface = analysis.dual().surface;
  const auto node = [&](bool is_hub) {
    hub.push_back(is_hub ? 1 : 0);
    offsets.push_back(static_cast<std::uint32_t>(vertices.size()));
  };
  for (ChordId k : chords.sheet_ids()) {
    for (QuadLinkId l : chords.links(k)) {
      const auto chain = q.link_vertices(l);
      for (SurfaceVertexId v : chain) vertices.push_back(v.value);
      if (q.link_closed(l) && !chain.empty()) vertices.push_back(chain[0].value);
      node(false);
    }
    for (const ChordVisit& visit : chords.visits(k)) {
      const QuadComponentId c = visit.component;
      for (std::uint32_t d = 0; d < 2; ++d) {
        if (d >= q.component_directions(c) || chords.sheet_of(c, d) != k) continue;
        if (q.component_direction_links(c, d).size() == 2) continue;
        for (std::uint32_t f : q.component_faces(c))
          for (std::uint32_t v : surface.face_vertices(f)) vertices.push_back(v);
        node(true);
      }
    }
  }
  return out;
}

// One dual surface's chord polylines, numbered within the surface: its vertices and its
// polygons' corners (the sides) from 0. add_chord_skeletons shifts them into the page's numbering.
struct SurfaceChordLines {
  ChordNodeCodes codes;
  std::vector<std::uint32_t> line_ends;  // per polyline, its end in codes.code
  std::vector<std::uint32_t> line_chord;
  std::vector<std::uint8_t> line_main;
};

SurfaceChordLines surface_chord_lines(const DualSurfaceAnalysis& analysis) {
  const ChordSkeletons& k = analysis.skeletons();
  const auto& main = analysis.chords().main().main;
  const ChordNodeLists nodes = chord_nodes(analysis);
  if (nodes.hub.size() != k.points.size() / 3) throw InternalError("explorer: chord nodes out of step with the skeleton points");
  SurfaceChordLines out;
  std::vector<std::uint32_t> point_nodes;  // each polyline point's node, in line order
  for (std::uint32_t line = 0; line < k.line_chord.size(); ++line) {
    point_nodes.insert(point_nodes.end(), k.lines[line].begin(), k.lines[line].end());
    if (k.line_closed[line] != 0 && !k.lines[line].empty()) point_nodes.push_back(k.lines[line][0]);
    out.line_ends.push_back(static_cast<std::uint32_t>(point_nodes.size()));
    out.line_chord.push_back(k.line_chord[line]);
    out.line_main.push_back(std::binary_search(main.begin(), main.end(), ChordId(k.line_chord[line])) ? 1 : 0);
  }
  const detail::Csr<std::uint32_t>& faces = analysis.dual().surface.faces();
  out.codes = encode_chord_nodes(PolygonSides(faces.offsets, faces.items, analysis.dual().vertex_link.size()), nodes,
                                 point_nodes);
  return out;
}

// Chord skeletons of every dual surface: polylines with their sheet, chord and main flag. Their
// points are not sent: each polyline point's node (in line order, so that neighbouring nodes
// sit side by side; a node shared by two lines goes twice) goes as a code, mostly "the edge
// across the quad from the point before" (explorer_chord_nodes.h), and the page computes the
// point. `chord_line_offsets` count those points. Coded surface by surface in parallel: a
// surface's first point never goes "across" from the surface before's last (their vertices
// differ), so this gives the codes of one pass over all surfaces' polygons together.
// The surfaces' polylines one after another, shifted into the page's numbering, as arrays.
void join_chord_lines(const DualSurfaceAnalyses& duals, const DualFaces& faces, const std::vector<SurfaceChordLines>& parts,
                      Arrays& a) {
  std::size_t points = 0, sides = 0, lists = 0, list_vertices = 0, lines = 0;
  for (const SurfaceChordLines& p : parts) {
    points += p.codes.code.size(), sides += p.codes.sides.size(), lists += p.codes.list_offsets.size() - 1;
    list_vertices += p.codes.list_vertices.size(), lines += p.line_ends.size();
  }
  ChordNodeCodes codes;
  codes.code.reserve(points), codes.sides.reserve(sides), codes.list_offsets.reserve(lists + 1);
  codes.list_vertices.reserve(list_vertices);
  std::vector<std::uint32_t> offsets{0}, line_sheet, line_chord;
  std::vector<std::uint8_t> line_main;
  offsets.reserve(lines + 1), line_sheet.reserve(lines), line_chord.reserve(lines), line_main.reserve(lines);
  for (std::size_t s = 0; s < parts.size(); ++s) {
    const SurfaceChordLines& p = parts[s];
    const auto point_base = static_cast<std::uint32_t>(codes.code.size());
    const auto list_base = static_cast<std::uint32_t>(codes.list_vertices.size());
    codes.code.insert(codes.code.end(), p.codes.code.begin(), p.codes.code.end());
    for (std::uint32_t side : p.codes.sides) codes.sides.push_back(faces.sheet_corners[s] + side);
    for (std::size_t i = 1; i < p.codes.list_offsets.size(); ++i) codes.list_offsets.push_back(list_base + p.codes.list_offsets[i]);
    for (std::uint32_t v : p.codes.list_vertices) codes.list_vertices.push_back(faces.sheet_vertices[s] + v);
    for (std::uint32_t end : p.line_ends) offsets.push_back(point_base + end);
    line_sheet.insert(line_sheet.end(), p.line_ends.size(), duals[s]->dual().sheet.value);
    line_chord.insert(line_chord.end(), p.line_chord.begin(), p.line_chord.end());
    line_main.insert(line_main.end(), p.line_main.begin(), p.line_main.end());
  }
  a.u8("chord_point_code", codes.code);
  a.u32_zigzag("chord_point_sides", codes.sides);
  a.u32_delta("chord_point_offsets", codes.list_offsets);
  a.u32_zigzag("chord_point_vertices", codes.list_vertices);
  a.u32_delta("chord_line_offsets", offsets);
  a.u32_delta("chord_line_sheet", line_sheet);
  a.u32("chord_line_chord", line_chord);
  a.u8("chord_line_main", line_main);
}

// Codes the surfaces not coded yet (`done`), in parallel; with `stop`, the surfaces not begun
// once it is set are left for later (the head start's work is taken when the page is written).
void code_surfaces(const DualSurfaceAnalyses& duals, std::vector<SurfaceChordLines>& parts, std::vector<std::uint8_t>& done,
                   const std::atomic<bool>* stop) {
  parts.resize(duals.size());
  done.resize(duals.size(), 0);
  tbb::parallel_for(std::size_t{0}, duals.size(), [&](std::size_t s) {
    if (done[s] != 0 || (stop != nullptr && stop->load(std::memory_order_relaxed))) return;
    parts[s] = surface_chord_lines(*duals[s]);
    done[s] = 1;
  });
}

void add_chord_skeletons(const DualSurfaceAnalyses& duals, const DualFaces& faces, Arrays& a) {
  std::vector<SurfaceChordLines> parts;
  std::vector<std::uint8_t> done;
  code_surfaces(duals, parts, done, nullptr);
  join_chord_lines(duals, faces, parts, a);
}


// Where each listed offending element of a failed or warning check is: its centroid.
void add_check_elements(const ExplorerInputs& in, Arrays& a) {
  std::vector<float> points;
  std::vector<std::uint32_t> check_of_point;
  const auto& checks = in.validation_json.at("checks");
  const Topology& topo = *in.topo;
  for (std::uint32_t c = 0; c < checks.size(); ++c) {
    const std::string element = checks[c].at("element").get<std::string>();
    for (const auto& id_json : checks[c].at("examples")) {
      const auto id = id_json.get<std::uint64_t>();
      std::vector<VertexId> vs;
      if (element == "hex" && id < topo.hex_count()) {
        for (std::uint32_t v : topo.hex_vertices(HexId(static_cast<std::uint32_t>(id)))) vs.push_back(VertexId(v));
      } else if (element == "face" && id < topo.face_count()) {
        for (VertexId v : topo.face_vertices(FaceId(static_cast<std::uint32_t>(id)))) vs.push_back(v);
      } else if (element == "edge" && id < topo.edge_count()) {
        for (VertexId v : topo.edge_vertices(EdgeId(static_cast<std::uint32_t>(id)))) vs.push_back(v);
      } else if (element == "vertex" && id < in.mesh->vertex_count()) {
        vs.push_back(VertexId(static_cast<std::uint32_t>(id)));
      }
      double s[3] = {0, 0, 0};
      for (VertexId v : vs) {
        const Point3 p = in.mesh->point(v);
        s[0] += p.x, s[1] += p.y, s[2] += p.z;
      }
      const double n = static_cast<double>(vs.size());
      if (vs.empty() || !std::isfinite(s[0] + s[1] + s[2])) continue;  // nothing to point at
      push_point(points, {s[0] / n, s[1] / n, s[2] / n});
      check_of_point.push_back(c);
    }
  }
  a.f32("check_points", points);
  a.u32_delta("check_point_check", check_of_point);
}

// The constraints view's arrays (explorer_constraints.h); the feature vertices are boundary
// vertices, so they are in the table. Capturing sheets' dual surfaces are carried up to a
// quarter of a quad per hex (at least 4096 quads): about 12 bytes per hex at most.
void add_constraints(const ExplorerInputs& in, const VertexTable& table, Arrays& a) {
  const ExplorerConstraintArrays c = explorer_constraint_arrays(
      *in.mesh, *in.topo, *in.dual, *in.constraints, std::max<std::size_t>(4096, in.topo->hex_count() / 4));
  const auto points = [&](const std::vector<VertexId>& vs) {
    std::vector<std::uint32_t> out;
    out.reserve(vs.size());
    for (VertexId v : vs) out.push_back(table[v]);
    return out;
  };
  a.u32("feature_face_surface", c.face_surface);
  a.u32("feature_face_sheet", c.face_sheet);
  a.u32_delta("feature_curve_offsets", c.curve_offsets);
  a.u32("feature_curve_edges", points(c.curve_ends));
  a.u32_delta("feature_vertices", points(c.vertices));
  a.u32_delta("feature_vertex_hex_offsets", c.vertex_hex_offsets);
  a.f32("feature_vertex_hex_centres", c.vertex_hex_centres);
  a.u32_delta("capture_chord_ids", c.chord_ids);
  a.u32_delta("capture_chord_offsets", c.chord_offsets);
  a.f32("capture_chord_points", c.chord_points);
  a.u32_delta("capture_sheet_ids", c.sheet_ids);
  a.u32_delta("capture_sheet_quad_offsets", c.sheet_quad_offsets);
  a.f32("capture_sheet_quads", c.sheet_quads);
}

// The fine-dual view's arrays (explorer_fine_dual.h): boundary edges are boundary vertices' pairs.
void add_fine_dual(const ExplorerInputs& in, const VertexTable& table, Arrays& a) {
  const ExplorerFineDualArrays f = explorer_fine_dual_arrays(*in.mesh, *in.topo, *in.dual);
  std::vector<std::uint32_t> ends;
  ends.reserve(f.edge_ends.size());
  for (VertexId v : f.edge_ends) ends.push_back(table[v]);
  a.u32_delta("fine_edge_ids", f.edge_ids);
  a.u32_zigzag("fine_edge_points", ends);
  a.u32("fine_edge_sheet", f.edge_sheet);
  a.u32("fine_edge_chord", f.edge_chord);
  if (!f.carried) return;
  a.u32_delta("fine_sheet_quad_offsets", f.sheet_quad_offsets);
  a.f32("fine_sheet_quads", f.sheet_quads);
  a.u32_delta("fine_chord_offsets", f.chord_offsets);
  a.f32("fine_chord_points", f.chord_points);
}

// An id as its number, whether it is a plain integer or a strong id.
template <class T>
std::uint64_t id_number(T v) {
  if constexpr (std::is_integral_v<T>) {
    return v;
  } else {
    return v.value;
  }
}

// The relation list (relation_list_json's values, the same accessors; a test compares the two)
// without each entry's key names, made straight from the relations: m and p (doubles) as JSON
// columns {"m": [...], "p": [...]}, the integer keys as typed arrays (add_relation_arrays), a
// fifth of the meta JSON on fine base complexes. The page puts the entries back (`relations.list`).
nlohmann::json relation_columns(const SheetDecomposition& d) {
  const auto n = static_cast<std::uint32_t>(d.relations().list().size());
  nlohmann::json columns = nlohmann::json::object();
  if (n == 0) return columns;
  nlohmann::json m = nlohmann::json::array(), p = nlohmann::json::array();
  for (std::uint32_t r = 0; r < n; ++r) {
    m.push_back(d.matrix().value(r));
    p.push_back(d.matrix().p(r));
  }
  columns["m"] = std::move(m);
  columns["p"] = std::move(p);
  return columns;
}

// The relations' integer keys, one array each: `relation_a` (increasing), `relation_b`,
// `relation_kind` (0 adjacent, 1 intersecting, 2 hybrid), `relation_I`, `relation_shared_components`,
// `relation_shared_side_patches`.
void add_relation_arrays(const SheetDecomposition& d, Arrays& a) {
  const auto list = d.relations().list();
  std::vector<std::uint32_t> ra, rb, groups, cells, sides;
  std::vector<std::uint8_t> kind;
  for (const auto& x : list) {
    ra.push_back(static_cast<std::uint32_t>(id_number(x.a)));
    rb.push_back(static_cast<std::uint32_t>(id_number(x.b)));
    kind.push_back(static_cast<std::uint8_t>(x.kind));
    groups.push_back(x.groups);
    cells.push_back(x.shared_cells);
    sides.push_back(x.shared_sides);
  }
  a.u32_delta("relation_a", ra);
  a.u32_zigzag("relation_b", rb);
  a.u8("relation_kind", kind);
  a.u32("relation_I", groups);
  a.u32("relation_shared_components", cells);
  a.u32("relation_shared_side_patches", sides);
}

// Whether the page may compute every relation's p and m from integers it already has, to the
// same doubles: the paper profile's p is shared_side_patches / (the two sheets' side-patch
// counts), one IEEE division as in the browser, and m is p, I or (p + 1) I (entry_value).
bool relation_p_from_side_patches(const SheetDecomposition& d) {
  if (d.profile() != MetricProfile::kPaper) return false;
  const auto list = d.relations().list();
  for (std::uint32_t r = 0; r < list.size(); ++r) {
    const auto& x = list[r];
    const double denom = static_cast<double>(d.side_patches(x.a).size() + d.side_patches(x.b).size());
    const double p = denom > 0 ? static_cast<double>(x.shared_sides) / denom : 0.0;
    if (std::bit_cast<std::uint64_t>(p) != std::bit_cast<std::uint64_t>(d.matrix().p(r)) ||
        std::bit_cast<std::uint64_t>(entry_value(x.kind, p, x.groups)) != std::bit_cast<std::uint64_t>(d.matrix().value(r)))
      return false;
  }
  return true;
}

}  // namespace

// What ExplorerHeadStart makes: the dual surfaces' polygons and the chord skeletons' arrays.
struct ExplorerHeadStart::Work {
  const DualSurfaceAnalyses* duals = nullptr;
  tbb::task_group group;
  bool waited = false, taken = false;
  std::exception_ptr error;
  // Low priority: the head start takes only the cores the analysis leaves idle.
  tbb::task_arena arena{tbb::task_arena::automatic, 0, tbb::task_arena::priority::low};
  std::atomic<bool> stop{false};  // set when the page is written: no new surface is begun
  DualFaces polygons;
  std::vector<SurfaceChordLines> chord_parts;
  std::vector<std::uint8_t> chord_done;
  bool hex_complex_matches = false;  // hex_complex_matches, when base_complex_is_mesh
};

namespace {

// The report sections whose numbers the page shows, made by the same functions as analyze's JSON.
// `p_derived`: the relations' m and p are not sent (relation_p_from_side_patches).
nlohmann::json report_sections(const ExplorerInputs& in, bool p_derived, DeferredJson& deferred) {
  nlohmann::json doc = in.validation_json;
  if (!in.analysed()) {
    doc["analysis"] = {{"done", false}, {"reason", in.reason}};
    return doc;
  }
  doc["analysis"] = {{"done", true}};
  doc["singularities"] = singularities_json(*in.topo, *in.sing, false);
  doc["base_complex"] = base_complex_json(*in.topo, *in.bc, false);
  doc["dual"] = dual_json(*in.dual, false);
  // Without the sheets' components, links, side patches and visits (the largest lists on fine
  // base complexes): the page takes components and side patches as arrays (add_sheet_lists).
  add_sheet_sections(doc, *in.sheets, false, &deferred, false);
  doc["relations"]["columns"] = p_derived ? nlohmann::json::object() : relation_columns(*in.sheets);
  doc["relations"]["kind_names"] = {relation_kind_name(RelationKind::kAdjacent),
                                    relation_kind_name(RelationKind::kIntersecting),
                                    relation_kind_name(RelationKind::kHybrid)};
  doc["dual_surfaces"] = dual_surfaces_json(*in.duals, false, &deferred);
  // With its per-surface, per-curve and per-vertex lists: the constraints view shows them all.
  doc["constraints"] = constraints_to_json(*in.topo, *in.constraints, true, &deferred);
  return doc;
}

// Each sheet's component and side-patch lists (the largest part of the meta JSON on fine base
// complexes) as typed arrays, CSR over sheets: `sheet_component_offsets`/`sheet_components` and
// `sheet_side_patch_offsets`/`sheet_side_patches`; the page puts them back into its sheet list.
// Whether every sheet's components are exactly its dual faces' components, increasing: then
// the page takes them from `dual_face_component` and they are not sent.
bool components_from_dual_faces(const SheetDecomposition& d, const DualSurfaceAnalyses& duals) {
  if (duals.size() != d.sheets().sheet_count()) return false;
  std::vector<std::uint32_t> seen;
  for (std::uint32_t s = 0; s < duals.size(); ++s) {
    seen.clear();
    for (ComponentId c : duals[s]->dual().face_component) seen.push_back(c.value);
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    const auto want = d.sheets().components(SheetId(s)).raw();
    if (!std::equal(seen.begin(), seen.end(), want.begin(), want.end())) return false;
  }
  return true;
}

// The side patches are shown only in the sheet panel, as their count and the first
// kExplorerListedIds ids (explorer/src/dom.js, idList): only those go, with each sheet's count.
inline constexpr std::size_t kExplorerListedIds = 40;

void add_sheet_lists(const SheetDecomposition& d, const DualSurfaceAnalyses& duals, bool derive, Arrays& a,
                     nlohmann::json& flags) {
  const bool derived = derive && components_from_dual_faces(d, duals);
  flags["sheet_components_from_dual_faces"] = derived;
  flags["sheet_side_patches_listed"] = kExplorerListedIds;
  std::vector<std::uint32_t> comp_offsets{0}, comps, side_offsets{0}, sides, side_counts;
  for (SheetId s : d.sheets().sheet_ids()) {
    const auto c = d.sheets().components(s).raw();
    const auto p = d.side_patches(s).raw();
    if (!derived) comps.insert(comps.end(), c.begin(), c.end());
    sides.insert(sides.end(), p.begin(), p.begin() + static_cast<std::ptrdiff_t>(std::min(p.size(), kExplorerListedIds)));
    comp_offsets.push_back(static_cast<std::uint32_t>(comps.size()));
    side_offsets.push_back(static_cast<std::uint32_t>(sides.size()));
    side_counts.push_back(static_cast<std::uint32_t>(p.size()));
  }
  if (!derived) {
    a.u32_delta("sheet_component_offsets", comp_offsets);
    a.u32_zigzag("sheet_components", comps);
  }
  a.u32_delta("sheet_side_patch_offsets", side_offsets);
  a.u32_zigzag("sheet_side_patches", sides);
  a.u32("sheet_side_patch_counts", side_counts);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}


// The typed arrays of the page (`derived` gets which lists the page rebuilds from others).
Arrays page_arrays(const ExplorerInputs& in, nlohmann::json& derived, ExplorerHeadStart::Work* early) {
  // The vertices the page draws (boundary and structure, marked side by side), the frame, and
  // whether the page may rebuild the base complex from corners: four independent scans.
  std::vector<FaceId> faces;
  VertexTable table(in.mesh->vertex_count());
  Frame frame;
  bool maybe_corners = false;
  tbb::parallel_invoke(
      [&] {
        faces = boundary_faces(*in.topo);
        for (FaceId f : faces)
          for (VertexId v : in.topo->face_vertices(f)) table.mark_shared(v);
      },
      [&] {
        if (in.analysed()) mark_structure(in, table);
      },
      [&] { frame = frame_of(*in.mesh); },
      // The links are made at once unless the page may well rebuild them (then only if it cannot).
      [&] { maybe_corners = in.analysed() && in.derive && base_complex_is_mesh(*in.topo, *in.bc); });
  table.number();
  Arrays a, link_head, link_tail, duals, chords, rest;
  a.frame = link_head.frame = link_tail.frame = duals.frame = chords.frame = rest.frame = frame;
  // The first frame's arrays first (the page's first piece), then the others; sets made side by
  // side (they read the same inputs and nothing else) and joined in a fixed order.
  const auto first = [&] {
    a.f32("points", table.points(*in.mesh));
    add_boundary(in, faces, table, a);
    add_check_elements(in, a);
    if (in.analysed()) add_structure(in, table, a);
  };
  if (!in.analysed()) {
    first();
    a.end_first_frame();
    return a;
  }
  nlohmann::json dual_flags = nlohmann::json::object(), rest_flags = nlohmann::json::object();
  std::optional<DualFaces> made_here;
  if (early == nullptr) made_here.emplace(dual_faces(*in.duals));
  const DualFaces& polygons = early != nullptr ? early->polygons : *made_here;
  std::optional<std::vector<std::uint32_t>> corners;  // when the page rebuilds the base complex
  const auto links = [&] { add_links(*in.topo, *in.bc, table, link_head, link_tail); };
  tbb::parallel_invoke(first, [&] { if (!maybe_corners) links(); },
                       [&] {
                         if (maybe_corners && (early != nullptr ? early->hex_complex_matches
                                                                : hex_complex_matches(*in.topo, *in.bc, *in.duals, polygons)))
                           corners = component_corners(*in.topo, table);
                         add_dual_surfaces(in, polygons, table, corners, duals, dual_flags);
                         // With the links from the dual faces, the page anchors each component at
                         // the mean of its links' dual-surface points; otherwise the centroids are sent.
                         if (!dual_flags.at("component_links_from_dual_faces").get<bool>())
                           add_component_centroids(in, duals);
                       },
                       [&] {
                         if (early == nullptr) {
                           add_chord_skeletons(*in.duals, polygons, chords);
                         } else {  // the surfaces the head start had not begun, then all of them joined
                           code_surfaces(*in.duals, early->chord_parts, early->chord_done, nullptr);
                           join_chord_lines(*in.duals, polygons, early->chord_parts, chords);
                         }
                       },
                       [&] {
                         if (in.constraints != nullptr) add_constraints(in, table, rest);
                         add_fine_dual(in, table, rest);
                         add_sheet_lists(*in.sheets, *in.duals, in.derive, rest, rest_flags);
                         add_relation_arrays(*in.sheets, rest);
                       });
  if (!corners && maybe_corners) links();
  // A fine base complex's first frame shows no link (explorer/src/state.js): what it draws ends
  // with the links' offsets.
  if (early != nullptr) {  // used up (explorer_data takes the work once)
    early->polygons = DualFaces{};
    early->chord_parts = {};
  }
  if (!corners) a.append(std::move(link_head));
  a.end_first_frame();
  if (!corners) a.append(std::move(link_tail));
  a.append(std::move(duals));
  a.append(std::move(chords));
  a.append(std::move(rest));
  derived.update(dual_flags);
  derived.update(rest_flags);
  return a;
}

}  // namespace

ExplorerHeadStart::ExplorerHeadStart() = default;
ExplorerHeadStart::~ExplorerHeadStart() { wait(); }

void ExplorerHeadStart::start(const Topology& topo, const BaseComplex& bc, const DualSurfaceAnalyses& duals) {
  if (work_) return;
  work_ = std::make_unique<Work>();
  work_->duals = &duals;
  Work* w = work_.get();
  w->arena.execute([w, &topo, &bc] {
    w->group.run([w, &topo, &bc] {
      w->polygons = dual_faces(*w->duals);
      tbb::parallel_invoke([w] { code_surfaces(*w->duals, w->chord_parts, w->chord_done, &w->stop); },
                           [w, &topo, &bc] {
                             w->hex_complex_matches = base_complex_is_mesh(topo, bc) &&
                                                      hex_complex_matches(topo, bc, *w->duals, w->polygons);
                           });
    });
  });
}

void ExplorerHeadStart::wait() noexcept {
  if (!work_ || work_->waited) return;
  work_->stop = true;
  Work* w = work_.get();
  try {
    w->arena.execute([w] { w->group.wait(); });
  } catch (...) {
    work_->error = std::current_exception();
  }
  work_->waited = true;
}

ExplorerHeadStart::Work* ExplorerHeadStart::take(const DualSurfaceAnalyses& duals) {
  wait();
  if (!work_ || work_->duals != &duals || work_->taken) return nullptr;
  if (work_->error) std::rethrow_exception(work_->error);
  work_->taken = true;
  return work_.get();
}

ExplorerData explorer_data(const ExplorerInputs& in, ExplorerHeadStart* head_start) {
  if (in.mesh == nullptr || in.topo == nullptr) throw UsageError("explorer_data: mesh and topology needed");
  // The arrays and the report sections read the same inputs and nothing else: side by side.
  Arrays a;
  nlohmann::json derived = nlohmann::json::object(), report;
  const bool p_derived = in.analysed() && in.derive && relation_p_from_side_patches(*in.sheets);
  ExplorerHeadStart::Work* early = head_start != nullptr && in.analysed() ? head_start->take(*in.duals) : nullptr;
  // The report's long lists are deferred: written straight into the payload (payload_head).
  auto deferred = std::make_shared<DeferredJson>();
  tbb::parallel_invoke([&] { a = page_arrays(in, derived, early); },
                       [&] { report = report_sections(in, p_derived, *deferred); });
  if (in.analysed()) derived["relation_p_from_side_patches"] = p_derived;
  const Frame& f = a.frame;
  nlohmann::json meta = {{"format", "hexproof-explorer-7"}, {"title", in.title},  {"summary", lines_of(in.summary)},
                         {"analysed", in.analysed()},        {"reason", in.reason}, {"report", std::move(report)},
                         {"frame", {{"origin", {f.origin[0], f.origin[1], f.origin[2]}}, {"step", f.step}}},
                         {"derived", std::move(derived)},    {"arrays", std::move(a.meta)}};
  const std::size_t first_end = a.first_end;
  return {std::move(meta), std::move(a).take_segments(), first_end, std::move(deferred)};
}

nlohmann::json explorer_meta(const ExplorerData& data) {
  if (!data.deferred || data.deferred->empty()) return data.meta;
  std::ostringstream text;
  JsonWriter w(text, /*pretty=*/false, data.deferred.get());
  w.value(data.meta);
  w.finish();
  return nlohmann::json::parse(text.str());
}

std::size_t ExplorerData::byte_count() const {
  std::size_t n = 0;
  for (const std::string& segment : segments) n += segment.size();
  return n;
}

std::string explorer_bytes(const ExplorerData& data) {
  std::string out;
  out.reserve(data.byte_count());
  for (const std::string& segment : data.segments) out += segment;
  return out;
}

namespace {

// The packed payload's start: the meta's length (u32), the meta, zero padding to 4 bytes. The
// meta's deferred lists are written as the walk reaches them, in parallel chunks (the bytes
// are those of nlohmann's dump() of the whole document).
std::string payload_head(const ExplorerData& data) {
  std::string head(4, '\0');
  if (data.deferred && !data.deferred->empty()) {
    std::ostringstream text;
    JsonWriter w(text, /*pretty=*/false, data.deferred.get(), /*parallel_lists=*/true);
    w.value(data.meta);
    w.finish();
    head += std::move(text).str();
  } else {
    head += data.meta.dump();
  }
  const auto n = static_cast<std::uint32_t>(head.size() - 4);
  std::memcpy(head.data(), &n, 4);
  head.resize((head.size() + 3) / 4 * 4, '\0');
  if (head.size() + data.byte_count() > 0xFFFFFFF0u) throw std::length_error("explorer payload over 4 GB");
  return head;
}

// The packed payload (`head`, then the arrays' segments) as parts one after another, and a range
// of it as one view: of a part when the range lies in one, else joined into `storage`.
class PackedPayload {
 public:
  PackedPayload(std::string_view head, const std::vector<std::string>& segments) {
    parts_.emplace_back(head);
    for (const std::string& s : segments) parts_.emplace_back(s);
    starts_.push_back(0);
    for (std::string_view p : parts_) starts_.push_back(starts_.back() + p.size());
  }
  std::size_t size() const { return starts_.back(); }
  std::string_view range(std::size_t begin, std::size_t end, std::string& storage) const {
    std::size_t k = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), begin) - starts_.begin()) - 1;
    if (k >= parts_.size()) return {};
    if (end <= starts_[k + 1]) return parts_[k].substr(begin - starts_[k], end - begin);
    storage.clear();
    for (; k < parts_.size() && starts_[k] < end; ++k) {
      const std::size_t from = std::max(begin, starts_[k]) - starts_[k], to = std::min(end, starts_[k + 1]) - starts_[k];
      storage.append(parts_[k].substr(from, to - from));
    }
    return storage;
  }

 private:
  std::vector<std::string_view> parts_;
  std::vector<std::size_t> starts_;
};

std::string gzip_base64(std::string_view piece) { return io::base64_encode(gzip_each({piece}).front()); }

}  // namespace

std::vector<std::string> explorer_payload_pieces(const ExplorerData& data) {
  // The packed payload is the head then the arrays' segments; it is never put together: a piece
  // inside one part is a view of it, and only a piece that straddles two is copied.
  const std::size_t bytes = data.byte_count();
  const std::size_t first_bytes = std::min(data.first_bytes, bytes);
  if (first_bytes < bytes && bytes >= kExplorerPieceBytes) {
    // Then the payload is more than a piece and the first piece ends inside the bytes: the
    // pieces after it are blocks of the bytes from first_bytes on, whatever the meta's length,
    // so they are deflated while the meta is still being written.
    const PackedPayload arrays({}, data.segments);
    std::vector<std::size_t> begins;
    for (std::size_t at = first_bytes; at < bytes; at += kExplorerPieceBytes) begins.push_back(at);
    std::vector<std::string> out(begins.size() + 1);
    tbb::parallel_for(std::size_t{0}, out.size(), [&](std::size_t k) {
      std::string storage;
      if (k == 0) {
        std::string piece = payload_head(data);
        piece.append(arrays.range(0, first_bytes, storage));
        out[0] = gzip_base64(piece);
      } else {
        out[k] = gzip_base64(arrays.range(begins[k - 1], std::min(bytes, begins[k - 1] + kExplorerPieceBytes), storage));
      }
    });
    return out;
  }
  const std::string head = payload_head(data);
  const PackedPayload packed(head, data.segments);
  std::vector<std::size_t> ends = payload_cuts(packed.size(), head.size() + first_bytes, kExplorerPieceBytes);
  ends.push_back(packed.size());
  std::vector<std::string> storage(ends.size());
  std::vector<std::string_view> pieces;
  for (std::size_t k = 0, begin = 0; k < ends.size(); begin = ends[k++]) pieces.push_back(packed.range(begin, ends[k], storage[k]));
  std::vector<std::string> out = gzip_each(pieces);
  tbb::parallel_for(std::size_t{0}, out.size(), [&](std::size_t k) { out[k] = io::base64_encode(out[k]); });
  return out;
}

std::string explorer_payload(const ExplorerData& data) {
  std::string out;
  for (const std::string& p : explorer_payload_pieces(data)) {
    if (!out.empty()) out += '\n';
    out += p;
  }
  return out;
}

std::vector<double> explorer_array(const ExplorerData& data, const std::string& name) {
  const auto& entry = data.meta.at("arrays").at(name);
  const std::string type = entry.at("type").get<std::string>(), encoding = entry.at("encoding").get<std::string>();
  const auto n = entry.at("count").get<std::size_t>();
  const auto offset = entry.at("offset").get<std::size_t>();
  const auto planes = entry.at("planes").get<std::size_t>();
  const std::string bytes = explorer_bytes(data);
  if (planes > 4 || offset + n * planes > bytes.size())
    throw std::out_of_range("explorer array " + name + " past the end");
  std::vector<double> out(n);
  const auto byte = [&](std::size_t at) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])); };
  const auto& frame = data.meta.at("frame");
  const double step = frame.at("step").get<double>();
  const std::size_t stride = entry.contains("stride") ? entry.at("stride").get<std::size_t>() : 1;
  std::uint32_t prev = 0;
  std::int64_t q[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t u = 0;
    for (std::size_t b = 0; b < planes; ++b) u |= byte(offset + b * n + i) << (8 * b);
    if (encoding == "quantized") {
      q[i % 3] += unzigzag(u);
      out[i] = static_cast<float>(frame.at("origin")[i % 3].get<double>() + static_cast<double>(q[i % 3]) * step);
    } else if (encoding == "zigzag") {
      const std::int64_t before = i >= stride ? static_cast<std::int64_t>(out[i - stride]) : 0;
      out[i] = static_cast<double>(static_cast<std::uint32_t>(before + unzigzag(u)));
    } else {
      prev = encoding == "delta" ? prev + u : u;
      out[i] = prev;
    }
  }
  return out;
}

}  // namespace hexproof
