#include "generators/extract.h"

#include <algorithm>
#include <array>
#include <vector>

#include "generators/dice.h"
#include "reference/dual/fine_dual.h"
#include "reference/topology/topology.h"

namespace hexproof::generators {

HexMesh extract_sheet(const HexMesh& mesh, std::uint32_t a, std::uint32_t b) {
  const std::uint32_t sheet = sheet_of_edge(mesh, a, b);
  const Topology topo = Topology::build(mesh);
  if (!topo.is_manifold()) throw ExtractionRefused("the mesh is not manifold");
  const FineDual dual = FineDual::build(topo);
  if (dual.sheet(sheet).self_intersecting()) {
    throw ExtractionRefused("the sheet crosses itself (a hex lies on it twice): collapsing it would fold hexes");
  }
  // Each sheet edge merges its two ends; ends shared by two sheet edges would merge three.
  const std::size_t nv = mesh.vertex_count();
  std::vector<std::uint32_t> target(nv);
  for (std::uint32_t v = 0; v < nv; ++v) target[v] = v;
  std::vector<std::uint8_t> used(nv, 0);
  HexMesh out;
  out.coords = mesh.coords;
  for (std::uint32_t e = 0; e < topo.edge_count(); ++e) {
    if (dual.sheet_of_edge(EdgeId(e)) != sheet) continue;
    const auto ends = topo.edge_vertices(EdgeId(e));
    for (VertexId v : ends) {
      if (used[v.value]++) {
        throw ExtractionRefused("two edges of the sheet meet at vertex " + std::to_string(v.value) +
                                ": collapsing both would merge three vertices");
      }
    }
    target[ends[1].value] = ends[0].value;
    for (int k = 0; k < 3; ++k) {
      out.coords[3 * ends[0].value + k] =
          0.5 * (mesh.coords[3 * ends[0].value + k] + mesh.coords[3 * ends[1].value + k]);
    }
  }
  // Keep the other hexes, re-pointed; then drop the vertices nobody uses and renumber.
  std::vector<std::uint8_t> in_sheet(mesh.hex_count(), 0);
  for (HexId h : dual.sheet_hexes(sheet)) in_sheet[h.value] = 1;
  std::vector<std::uint32_t> kept;
  for (std::uint32_t h = 0; h < mesh.hex_count(); ++h) {
    if (in_sheet[h]) continue;
    std::array<std::uint32_t, 8> v{};
    for (int i = 0; i < 8; ++i) v[i] = target[mesh.hex_vertices[8 * std::size_t{h} + i]];
    std::array<std::uint32_t, 8> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      throw ExtractionRefused("hex " + std::to_string(h) + " would lose a corner (two of its vertices merge)");
    }
    kept.insert(kept.end(), v.begin(), v.end());
  }
  if (kept.empty()) throw ExtractionRefused("the sheet holds every hex: nothing would be left");
  std::vector<std::uint32_t> new_id(nv, 0xFFFFFFFFu);
  for (std::uint32_t v : kept) new_id[v] = 0;
  HexMesh result;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (new_id[v] == 0xFFFFFFFFu) continue;
    new_id[v] = static_cast<std::uint32_t>(result.vertex_count());
    result.add_vertex(out.coords[3 * v], out.coords[3 * v + 1], out.coords[3 * v + 2]);
  }
  result.hex_vertices.reserve(kept.size());
  for (std::uint32_t v : kept) result.hex_vertices.push_back(new_id[v]);
  const Topology check = Topology::build(result);
  if (!check.overused_faces().empty()) throw ExtractionRefused("the collapse would put a face on three hexes");
  if (!check.non_manifold_edges().empty()) throw ExtractionRefused("the collapse would split the hexes around an edge");
  for (std::uint32_t f = 0; f < check.face_count(); ++f) {
    const auto hf = check.face_halffaces(FaceId(f));
    if (hf.size() == 2 && hf[0].hex() == hf[1].hex())
      throw ExtractionRefused("the collapse would glue a hex to itself");
  }
  std::vector<std::array<std::uint32_t, 8>> keys;
  for (std::size_t h = 0; h < result.hex_count(); ++h) {
    std::array<std::uint32_t, 8> k{};
    std::copy_n(result.hex_vertices.begin() + 8 * h, 8, k.begin());
    std::sort(k.begin(), k.end());
    keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) {
    throw ExtractionRefused("the collapse would leave two hexes on the same eight vertices");
  }
  return result;
}

}  // namespace hexproof::generators
