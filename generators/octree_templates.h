// Transition templates of the 3-refinement octree (marked-corner scheme, as in Schneiders'
// refinement and the octree methods of [Xu18]): a leaf cell some of whose corners touch a
// finer cell is split by one of four templates, chosen by which corners are marked.
//
//   no corner       1 hex (the cell itself)
//   one corner      4 hexes: a third-size cube at the corner and three frusta
//   one edge        11 hexes: the edge cut in three
//   one face        22 hexes: the face cut in 3 x 3
//
// Any other set of marked corners (two opposite corners, three, five, all eight ...) has no
// template: the cell must be refined instead. Every template shows on each of its faces the
// same 2D pattern for the same marked corners of that face (unsplit; the corner pattern of 3
// quads; the edge pattern of 7 quads; the 3 x 3 grid), with the same points, so neighbouring
// templates always conform. Points lie on a lattice of sixths of the cell edge.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace hexproof::generators {

// A template point in sixths of the cell edge: 0..6 along x, y, z.
using SixthPoint = std::array<std::uint8_t, 3>;
// One hex of a template, corners in the reference-cell numbering, positively oriented.
using TemplateHex = std::array<SixthPoint, 8>;

enum class TemplateKind : std::uint8_t { kWhole, kCorner, kEdge, kFace, kRefine };

struct CellTemplate {
  TemplateKind kind = TemplateKind::kRefine;
  std::span<const TemplateHex> hexes;  // empty for kRefine
};

// The template for a set of marked corners (bit c = reference-cell corner c).
CellTemplate cell_template(std::uint8_t marked_corners);

// Hexes per template kind: 1, 4, 11, 22 (0 for kRefine).
std::size_t template_hex_count(TemplateKind kind);

}  // namespace hexproof::generators
