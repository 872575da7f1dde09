#include "validators/mitchell_checks.h"

#include <algorithm>
#include <array>
#include <vector>

#include "validators/boundary_checks.h"
#include "validators/parallel_flags.h"

namespace hexproof::validators {
namespace {

using u32 = std::uint32_t;

template <std::size_t N>
bool all_distinct(std::array<u32, N> a) {
  std::sort(a.begin(), a.end());
  return std::adjacent_find(a.begin(), a.end()) == a.end();
}

// Conditions 1, 3, 5 and 6 by a pass over every edge, face and hex.
void add_repeated_vertex_conditions(const Topology& topo, CheckResult& m1, CheckResult& m3, CheckResult& m5,
                                    CheckResult& m6) {
  const std::vector<std::uint8_t> edge_flags =
      parallel_flags<NoScratch>(topo.edge_count(), [&](std::size_t e, NoScratch&) {
        const auto ends = topo.edge_vertices(EdgeId(static_cast<u32>(e)));
        return std::uint8_t{ends[0] == ends[1]};
      });
  for (std::size_t e = 0; e < edge_flags.size(); ++e) {
    if (edge_flags[e]) m1.add(e);
  }
  constexpr std::uint8_t kM3 = 1, kM5 = 2;
  const std::vector<std::uint8_t> face_flags =
      parallel_flags<NoScratch>(topo.face_count(), [&](std::size_t f, NoScratch&) {
        const FaceId fid(static_cast<u32>(f));
        const auto hfs = topo.face_halffaces(fid);
        std::uint8_t out = 0;
        if (hfs.size() >= 2 && (hfs.size() != 2 || hfs[0].hex() == hfs[1].hex())) out |= kM3;
        const auto edges = topo.face_edges(fid);
        if (!all_distinct(std::array<u32, 4>{edges[0].value, edges[1].value, edges[2].value, edges[3].value}))
          out |= kM5;
        return out;
      });
  for (std::size_t f = 0; f < face_flags.size(); ++f) {
    if (face_flags[f] & kM3) m3.add(f);
    if (face_flags[f] & kM5) m5.add(f);
  }
  const std::vector<std::uint8_t> hex_flags =
      parallel_flags<NoScratch>(topo.hex_count(), [&](std::size_t h, NoScratch&) {
        std::array<u32, 6> faces{};
        for (int f = 0; f < 6; ++f) faces[f] = topo.hex_face(HexId(static_cast<u32>(h)), f).value;
        return std::uint8_t{!all_distinct(faces)};
      });
  for (std::size_t h = 0; h < hex_flags.size(); ++h) {
    if (hex_flags[h]) m6.add(h);
  }
}

}  // namespace

void add_mitchell_checks(const HexMesh& mesh, const Topology& topo, ValidationReport& report) {
  add_mitchell_checks(topo, boundary_star_flags(mesh, topo), report);
}

void add_mitchell_checks(const Topology& topo, const std::vector<std::uint8_t>& star_flags, ValidationReport& report,
                         bool repeated_vertices) {
  CheckResult m1 =
      CheckResult::make("mitchell_1_edge_has_two_distinct_vertices", "edge",
                        "An edge joins a vertex to itself (dual: a 2-cell not between two distinct 3-cells).");
  CheckResult m2 =
      CheckResult::make("mitchell_2_every_vertex_in_a_hex", "vertex",
                        "A vertex lies in no hex (dual: a 3-cell containing no 2-cell).", Severity::kWarning);
  CheckResult m3 = CheckResult::make("mitchell_3_interior_face_in_two_distinct_hexes", "face",
                                     "An interior face is not in exactly two distinct hexes (dual: a chord segment "
                                     "without two distinct centroids).");
  CheckResult m4 = CheckResult::make("mitchell_4_boundary_star_is_one_disk", "vertex",
                                     "The boundary faces at a boundary vertex do not form one cycle (dual: a cell "
                                     "containing more than one surface cell of one dimension lower).");
  CheckResult m5 = CheckResult::make("mitchell_5_face_has_four_distinct_edges", "face",
                                     "A face does not have four distinct edges (dual: a chord segment not in four "
                                     "distinct 2-cells).");
  CheckResult m6 = CheckResult::make("mitchell_6_hex_has_six_distinct_faces", "hex",
                                     "A hex does not have six distinct faces (dual: a centroid not in six paired chord "
                                     "segments).");
  CheckResult m7 = CheckResult::make("mitchell_7_vertex_pair_has_one_edge_fan", "edge",
                                     "The hexes around the vertex pair of an edge do not form one fan, so the pair is "
                                     "joined by two or more edges (dual: two 3-cells sharing two or more 2-cells).");

  if (repeated_vertices) {
    add_repeated_vertex_conditions(topo, m1, m3, m5, m6);
  } else {
    for (FaceId f : topo.overused_faces()) m3.add(f.value);
  }
  const std::vector<std::uint8_t> unused =
      parallel_flags<NoScratch>(topo.vertex_count(), [&](std::size_t v, NoScratch&) {
        return std::uint8_t{topo.vertex_hexes(VertexId(static_cast<u32>(v))).empty()};
      });
  for (std::size_t v = 0; v < unused.size(); ++v) {
    if (unused[v]) m2.add(v);
  }
  for (std::size_t v = 0; v < star_flags.size(); ++v) {
    if (star_flags[v] & kStarNotOneCycle) m4.add(v);
  }
  for (EdgeId e : topo.non_manifold_edges()) m7.add(e.value);

  for (CheckResult* c : {&m1, &m2, &m3, &m4, &m5, &m6, &m7}) report.checks.push_back(std::move(*c));
}

}  // namespace hexproof::validators
