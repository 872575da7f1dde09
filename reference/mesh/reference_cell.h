// The one reference hexahedron every file in hexproof refers to (VTK / Medit numbering).
//
//            7 ------ 6            local faces (outward, right-hand rule):
//           /|       /|              0: x-  {0,4,7,3}     1: x+  {1,2,6,5}
//          / |      / |              2: y-  {0,1,5,4}     3: y+  {3,7,6,2}
//         4 ------ 5  |              4: z-  {0,3,2,1}     5: z+  {4,5,6,7}
//         |  3 ----|- 2            face f and face f^1 are opposite; f/2 is its normal axis.
//         | /      | /
//         |/       |/              local edges, grouped by direction (edge e runs along e/4):
//         0 ------ 1                 x (0->1): 0:{0,1} 1:{3,2} 2:{4,5} 3:{7,6}
//                                    y (0->3): 4:{0,3} 5:{1,2} 6:{4,7} 7:{5,6}
//       z                            z (0->4): 8:{0,4} 9:{1,5} 10:{2,6} 11:{3,7}
//       | y
//       |/                         Bottom face 0-1-2-3, top face 4-5-6-7 above it; a hex with
//       +--- x                     this layout in the unit cube has positive volume.
//
// Half-face ids are 6*hex + local face, half-edge ids 12*hex + local edge: they are arithmetic,
// never stored.
#pragma once

#include <array>
#include <cstdint>

namespace hexproof::cell {

inline constexpr int kVertices = 8;
inline constexpr int kFaces = 6;
inline constexpr int kEdges = 12;

inline constexpr std::array<std::array<std::uint8_t, 4>, 6> kFaceVertices{
    {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}};

inline constexpr std::array<std::array<std::uint8_t, 2>, 12> kEdgeVertices{{{0, 1},
                                                                            {3, 2},
                                                                            {4, 5},
                                                                            {7, 6},  // x
                                                                            {0, 3},
                                                                            {1, 2},
                                                                            {4, 7},
                                                                            {5, 6},  // y
                                                                            {0, 4},
                                                                            {1, 5},
                                                                            {2, 6},
                                                                            {3, 7}}};  // z

constexpr int opposite_face(int f) { return f ^ 1; }
constexpr int face_axis(int f) { return f / 2; }
constexpr int edge_axis(int e) { return e / 4; }

// The three corner neighbours of each vertex, ordered (x, y, z)-like so that the determinant
// of (n0 - v, n1 - v, n2 - v) is positive on an untangled hex.
inline constexpr std::array<std::array<std::uint8_t, 3>, 8> kCornerNeighbours{
    {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

namespace detail {
constexpr bool face_has(int f, int v) {
  for (auto x : kFaceVertices[f]) {
    if (x == v) return true;
  }
  return false;
}
constexpr std::array<std::array<std::uint8_t, 2>, 12> make_edge_faces() {
  std::array<std::array<std::uint8_t, 2>, 12> out{};
  for (int e = 0; e < 12; ++e) {
    int n = 0;
    for (int f = 0; f < 6; ++f) {
      if (face_has(f, kEdgeVertices[e][0]) && face_has(f, kEdgeVertices[e][1])) {
        out[e][n++] = static_cast<std::uint8_t>(f);
      }
    }
  }
  return out;
}
// Local edge of each side of each face: side k runs from corner k to corner k+1.
constexpr std::array<std::array<std::uint8_t, 4>, 6> make_face_edges() {
  std::array<std::array<std::uint8_t, 4>, 6> out{};
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < 4; ++k) {
      int a = kFaceVertices[f][k], b = kFaceVertices[f][(k + 1) % 4];
      for (int e = 0; e < 12; ++e) {
        int p = kEdgeVertices[e][0], q = kEdgeVertices[e][1];
        if ((p == a && q == b) || (p == b && q == a)) out[f][k] = static_cast<std::uint8_t>(e);
      }
    }
  }
  return out;
}
}  // namespace detail

// The two local faces that contain local edge e.
inline constexpr auto kEdgeFaces = detail::make_edge_faces();
// The four local edges of face f, side k joining face corners k and k+1.
inline constexpr auto kFaceEdges = detail::make_face_edges();

// Does local face f run along local edge e from its first to its second vertex (outward
// orientation)? Around an edge a->b, the face that runs a->b comes after the hex in the
// counter-clockwise (right-hand about a->b) order, the one that runs b->a before it.
constexpr bool face_runs_along(int f, int e) {
  for (int k = 0; k < 4; ++k) {
    if (kFaceVertices[f][k] == kEdgeVertices[e][0] && kFaceVertices[f][(k + 1) % 4] == kEdgeVertices[e][1]) {
      return true;
    }
  }
  return false;
}

}  // namespace hexproof::cell
