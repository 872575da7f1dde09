#include "reference/export/explorer_hex_complex.h"

#include <algorithm>
#include <array>
#include <numeric>

#include "reference/mesh/reference_cell.h"

namespace hexproof {
namespace {

// Each axis's 4 local edges in cyclic order: consecutive ones share a face (reference_cell.h).
constexpr std::array<std::array<int, 4>, 3> kAxisCycles{{{0, 1, 3, 2}, {4, 5, 7, 6}, {8, 9, 10, 11}}};

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

HexComplexArrays hex_complex_arrays(std::span<const std::uint32_t> corners, std::span<const std::uint32_t> edge_link,
                                    std::size_t link_count) {
  const std::size_t hexes = corners.size() / 8;
  HexComplexArrays out;
  out.link_ends.assign(2 * link_count, 0);
  std::vector<std::uint32_t> parent(link_count);
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t h = 0; h < hexes; ++h) {
    for (int e = 0; e < cell::kEdges; ++e) {
      const std::uint32_t a = corners[8 * h + cell::kEdgeVertices[e][0]],
                          b = corners[8 * h + cell::kEdgeVertices[e][1]];
      const std::uint32_t l = edge_link[12 * h + e];
      out.link_ends[2 * l] = std::min(a, b);
      out.link_ends[2 * l + 1] = std::max(a, b);
    }
    // The smallest of a cycle's four roots becomes the root of the others, so every class's
    // root is its smallest link (four finds per cycle, not two per pair).
    for (const auto& cycle : kAxisCycles) {
      std::array<std::uint32_t, 4> roots{};
      for (int k = 0; k < 4; ++k) roots[k] = find_root(parent, edge_link[12 * h + cycle[k]]);
      const std::uint32_t low = std::min(std::min(roots[0], roots[1]), std::min(roots[2], roots[3]));
      for (const std::uint32_t r : roots) parent[r] = low;
    }
  }
  // Sheets numbered by their smallest link; each sheet's links (its dual vertices) increasing.
  std::vector<std::uint32_t> sheet_of(link_count), sheet_number(link_count, 0xFFFFFFFFu), vertex_of(link_count);
  std::uint32_t sheets = 0;
  for (std::uint32_t l = 0; l < link_count; ++l) {
    const std::uint32_t r = find_root(parent, l);
    if (sheet_number[r] == 0xFFFFFFFFu) sheet_number[r] = sheets++;
    sheet_of[l] = sheet_number[r];
  }
  std::vector<std::uint32_t> vertex_offsets(sheets + 1, 0);
  for (std::uint32_t l = 0; l < link_count; ++l) ++vertex_offsets[sheet_of[l] + 1];
  std::partial_sum(vertex_offsets.begin(), vertex_offsets.end(), vertex_offsets.begin());
  out.dual_vertex_link.resize(link_count);
  std::vector<std::uint32_t> fill(vertex_offsets.begin(), vertex_offsets.end() - 1);
  for (std::uint32_t l = 0; l < link_count; ++l) {
    vertex_of[l] = fill[sheet_of[l]]++;
    out.dual_vertex_link[vertex_of[l]] = l;
  }
  // The (hex, axis) polygons grouped by sheet, in (hex, axis) order within each.
  out.sheet_faces.assign(sheets + 1, 0);
  for (std::size_t h = 0; h < hexes; ++h)
    for (const auto& cycle : kAxisCycles) ++out.sheet_faces[sheet_of[edge_link[12 * h + cycle[0]]] + 1];
  std::partial_sum(out.sheet_faces.begin(), out.sheet_faces.end(), out.sheet_faces.begin());
  const std::size_t faces = out.sheet_faces.back();
  out.face_offsets.resize(faces + 1);
  for (std::size_t f = 0; f <= faces; ++f) out.face_offsets[f] = static_cast<std::uint32_t>(4 * f);
  out.face_points.resize(4 * faces);
  out.face_component.resize(faces);
  fill.assign(out.sheet_faces.begin(), out.sheet_faces.end() - 1);
  for (std::size_t h = 0; h < hexes; ++h) {
    for (const auto& cycle : kAxisCycles) {
      std::array<std::uint32_t, 4> links{};
      for (int k = 0; k < 4; ++k) links[k] = edge_link[12 * h + cycle[k]];
      const int first = static_cast<int>(std::min_element(links.begin(), links.end()) - links.begin());
      const int step = links[(first + 1) % 4] < links[(first + 3) % 4] ? 1 : 3;
      const std::uint32_t f = fill[sheet_of[links[0]]]++;
      out.face_component[f] = static_cast<std::uint32_t>(h);
      for (int k = 0; k < 4; ++k) out.face_points[4 * f + k] = vertex_of[links[(first + k * step) % 4]];
    }
  }
  return out;
}

}  // namespace hexproof
