// What the explorer's constraints view draws ([SJ08] §3.1.3-3.1.5, the `constraints` section of
// the report): the feature surfaces, curves and vertices, and what captures each: the fine
// sheets of a surface (per boundary face its capturing sheet, and the sheets' dual surfaces
// while they stay small), the chords that follow a curve (polylines through their hexes'
// centres), the hexes cornered at a vertex (their centres).
#pragma once

#include <cstdint>
#include <vector>

#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof {

struct ExplorerConstraintArrays {
  std::vector<std::uint32_t> face_surface;  // per boundary face (increasing face id): its feature surface
  std::vector<std::uint32_t> face_sheet;    // per boundary face: its capturing fine sheet
  std::vector<std::uint32_t> curve_offsets{0};  // feature curves: CSR over edges
  std::vector<VertexId> curve_ends;             // 2 per edge, in the curve's walking order
  std::vector<VertexId> vertices;               // feature vertices, as the report lists them
  std::vector<std::uint32_t> vertex_hex_offsets{0};  // per feature vertex: CSR over its hexes
  std::vector<float> vertex_hex_centres;             // 3 per hex
  std::vector<std::uint32_t> chord_ids;              // chords capturing some curve, increasing
  std::vector<std::uint32_t> chord_offsets{0};       // per chord: CSR over polyline points
  std::vector<float> chord_points;                   // 3 per point (a closed chord repeats its first)
  std::vector<std::uint32_t> sheet_ids;              // capturing sheets whose dual surface is carried
  std::vector<std::uint32_t> sheet_quad_offsets{0};  // per carried sheet: CSR over quads
  std::vector<float> sheet_quads;                    // 12 per quad
};

// Dual surfaces of the capturing sheets are carried in increasing sheet order while their quads
// total at most `quad_budget` (the page stays a few bytes per hex on large meshes); the other
// capturing sheets are shown by their boundary faces only.
ExplorerConstraintArrays explorer_constraint_arrays(const HexMesh& mesh, const Topology& topo, const FineDual& dual,
                                                    const ConstraintReport& report, std::size_t quad_budget);

}  // namespace hexproof
