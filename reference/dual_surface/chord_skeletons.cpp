#include "reference/dual_surface/chord_skeletons.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "reference/common/edge_chains.h"

using namespace hexproof::detail;

namespace hexproof {
namespace {

// The graph of one chord's skeleton: nodes (link midpoints, component centres) and segments.
using NodeId = StrongId<struct SkeletonNodeTag>;
using SegmentId = StrongId<struct SkeletonSegmentTag>;

struct P {
  double x = 0, y = 0, z = 0;
};

P point(const PolygonSurface& s, SurfaceVertexId v) {
  const auto p = s.points();
  return {p[3 * v.value], p[3 * v.value + 1], p[3 * v.value + 2]};
}

// Arc-length midpoint of a link's polyline (closed links close back on their front); `pts` is scratch.
P link_midpoint(const PolygonSurface& s, const QuadBaseComplex& q, QuadLinkId l, std::vector<P>& pts) {
  pts.clear();
  for (SurfaceVertexId v : q.link_vertices(l)) pts.push_back(point(s, v));
  if (q.link_closed(l)) pts.push_back(pts.front());
  auto len = [](const P& a, const P& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); };
  double total = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) total += len(pts[i - 1], pts[i]);
  double run = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double d = len(pts[i - 1], pts[i]);
    if (run + d >= total / 2 && d > 0) {
      const double t = (total / 2 - run) / d;
      return {pts[i - 1].x + t * (pts[i].x - pts[i - 1].x), pts[i - 1].y + t * (pts[i].y - pts[i - 1].y),
              pts[i - 1].z + t * (pts[i].z - pts[i - 1].z)};
    }
    run += d;
  }
  return pts.front();
}

P component_centre(const PolygonSurface& s, const QuadBaseComplex& q, QuadComponentId c) {
  P out;
  std::size_t n = 0;
  for (std::uint32_t f : q.component_faces(c)) {
    for (std::uint32_t v : s.face_vertices(f)) {
      const P p = point(s, SurfaceVertexId(v));
      out.x += p.x;
      out.y += p.y;
      out.z += p.z;
      ++n;
    }
  }
  if (n) out = {out.x / n, out.y / n, out.z / n};
  return out;
}

}  // namespace

ChordSkeletons chord_skeletons(const PolygonSurface& surface, const QuadBaseComplex& complex,
                               const QuadChords& chords) {
  // One graph for all chords: each chord's nodes (link midpoints, then component centres) after
  // the previous chord's, its segments (sorted) after theirs. Chords share no node, so the
  // chains of the whole graph are those of each chord alone, numbered and walked the same
  // way (only the order of ids matters, and a chord's ids keep theirs), in chord order, and
  // one trace replaces a trace per chord.
  ChordSkeletons out;
  std::vector<double>& nodes = out.points;
  std::vector<std::array<NodeId, 2>> segments;
  std::vector<std::uint32_t> segment_chord;
  std::vector<P> scratch;  // one link's points, reused
  // A node per link (each is in one chord at most) and per hub; a segment per parallel link or so.
  std::size_t hubs = 0;
  for (QuadComponentId c : complex.components()) {
    for (std::uint32_t d = 0; d < 2 && d < complex.component_directions(c); ++d) {
      hubs += chords.sheet_of(c, d).valid() && complex.component_direction_links(c, d).size() != 2;
    }
  }
  nodes.reserve(3 * (complex.link_count() + hubs));
  segments.reserve(complex.link_count());
  segment_chord.reserve(complex.link_count());
  // Per 2D link, its index in its chord's links.
  std::vector<std::uint32_t> position(complex.link_count(), kNone);
  for (ChordId k : chords.sheet_ids()) {
    const auto links = chords.links(k).raw();
    for (std::uint32_t i = 0; i < links.size(); ++i) position[links[i]] = i;
  }
  for (ChordId k : chords.sheet_ids()) {
    const auto links = chords.links(k);  // increasing: node base + i is links[i]
    const auto base = static_cast<std::uint32_t>(nodes.size() / 3);
    const std::size_t first_segment = segments.size();
    for (QuadLinkId l : links) {
      const P m = link_midpoint(surface, complex, l, scratch);
      nodes.insert(nodes.end(), {m.x, m.y, m.z});
    }
    auto node_of = [&](QuadLinkId l) {
      std::uint32_t i = position[l.value];
      if (i >= links.size() || links[i] != l) {
        i = static_cast<std::uint32_t>(std::lower_bound(links.begin(), links.end(), l) - links.begin());
      }
      return NodeId(base + i);
    };
    for (const ChordVisit& visit : chords.visits(k)) {
      const QuadComponentId c = visit.component;
      for (std::uint32_t d = 0; d < 2; ++d) {
        if (d >= complex.component_directions(c) || chords.sheet_of(c, d) != k) continue;
        const auto parallel = complex.component_direction_links(c, d);
        if (parallel.size() == 2) {
          segments.push_back({node_of(parallel[0]), node_of(parallel[1])});
          continue;
        }
        const P centre = component_centre(surface, complex, c);
        const auto hub = NodeId(static_cast<std::uint32_t>(nodes.size() / 3));
        nodes.insert(nodes.end(), {centre.x, centre.y, centre.z});
        for (QuadLinkId l : parallel) segments.push_back({std::min(hub, node_of(l)), std::max(hub, node_of(l))});
      }
    }
    for (std::size_t i = first_segment; i < segments.size(); ++i) {
      if (segments[i][1] < segments[i][0]) std::swap(segments[i][0], segments[i][1]);
    }
    std::sort(segments.begin() + static_cast<std::ptrdiff_t>(first_segment), segments.end());
    segment_chord.resize(segments.size(), k.value);
  }
  std::vector<SegmentId> members(segments.size());
  for (std::uint32_t i = 0; i < segments.size(); ++i) members[i] = SegmentId(i);
  const std::vector<std::uint8_t> no_stop(nodes.size() / 3, 0);
  const auto chains = trace_chains<SegmentId>(
      nodes.size() / 3, segments.size(), [&](SegmentId e) { return segments[e.value]; }, members, no_stop);
  const std::size_t nl = chains.chains.size();
  out.lines.offsets.reserve(nl + 1);
  out.lines.items.reserve(chains.vertices.total() + nl);
  out.line_chord.reserve(nl);
  out.line_closed.reserve(nl);
  for (std::size_t c = 0; c < nl; ++c) {
    for (NodeId v : chains.vertices[c]) out.lines.push_row_item(v.value);
    if (chains.chains[c].closed) out.lines.push_row_item(chains.vertices[c][0].value);
    out.lines.close_row();
    out.line_chord.push_back(segment_chord[chains.edges[c][0].value]);
    out.line_closed.push_back(chains.chains[c].closed ? 1 : 0);
  }
  return out;
}

}  // namespace hexproof
