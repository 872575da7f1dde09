#include "reference/export/fine_sheet_quads.h"

#include "reference/mesh/reference_cell.h"

namespace hexproof {

void append_fine_sheet_quads(const HexMesh& mesh, const FineDual& dual, std::uint32_t sheet, std::vector<double>& out) {
  // The 4 local edges along each axis, in cyclic order around the mid-quad.
  static constexpr int kCycle[3][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {8, 9, 10, 11}};
  for (HexId h : dual.sheet_hexes(sheet)) {
    for (int axis = 0; axis < 3; ++axis) {
      if (dual.sheet_of_slot(h, axis) != sheet) continue;
      for (int e : kCycle[axis]) {
        const Point3 p = mesh.point(VertexId(mesh.hex_vertices[8 * h.value + cell::kEdgeVertices[e][0]]));
        const Point3 q = mesh.point(VertexId(mesh.hex_vertices[8 * h.value + cell::kEdgeVertices[e][1]]));
        out.insert(out.end(), {(p.x + q.x) / 2, (p.y + q.y) / 2, (p.z + q.z) / 2});
      }
    }
  }
}

}  // namespace hexproof
