// A hexahedral mesh as two flat arrays: point coordinates and 8 vertex ids per hex, in the
// numbering of reference_cell.h. Nothing else is stored; connectivity lives in Topology.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "reference/mesh/ids.h"

namespace hexproof {

struct Point3 {
  double x = 0, y = 0, z = 0;
};

// Feature tags a file may carry besides the mesh (Medit `Edges`/`Ridges` and `Corners`), as
// 0-based vertex ids; see docs/formats.md. Entries the reader could not use are counted in `dropped`.
struct FeatureTagSet {
  std::vector<std::array<std::uint32_t, 2>> edges;  // feature (ridge) edges by their two ends
  std::vector<std::uint32_t> corners;               // corner vertices
  std::uint32_t dropped = 0;

  bool operator==(const FeatureTagSet&) const = default;
};

struct HexMesh {
  std::vector<double> coords;               // 3 per vertex: x, y, z
  std::vector<std::uint32_t> hex_vertices;  // 8 per hex
  // Present only when the file had feature tags. Not part of the mesh: operator== ignores it,
  // and writers do not write it.
  std::optional<FeatureTagSet> feature_tags = std::nullopt;

  std::size_t vertex_count() const { return coords.size() / 3; }
  std::size_t hex_count() const { return hex_vertices.size() / 8; }

  Point3 point(VertexId v) const {
    const double* p = &coords[3 * std::size_t{v.value}];
    return {p[0], p[1], p[2]};
  }
  std::span<const std::uint32_t, 8> hex(HexId h) const {
    return std::span<const std::uint32_t, 8>(&hex_vertices[8 * std::size_t{h.value}], 8);
  }

  void add_vertex(double x, double y, double z) {
    coords.push_back(x);
    coords.push_back(y);
    coords.push_back(z);
  }
  void add_hex(const std::array<std::uint32_t, 8>& v) { hex_vertices.insert(hex_vertices.end(), v.begin(), v.end()); }

  bool operator==(const HexMesh& other) const { return coords == other.coords && hex_vertices == other.hex_vertices; }
};

// Largest hex count whose half-edge ids (12 per hex, with one spare bit) fit in 32 bits.
inline constexpr std::size_t kMaxHexes = (std::size_t{1} << 31) / 12;
inline constexpr std::size_t kMaxVertices = std::size_t{0xFFFFFFFE};

}  // namespace hexproof
