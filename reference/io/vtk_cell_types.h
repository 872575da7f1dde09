// VTK cell type numbers (vtkCellType.h) for messages about refused cells, shared by the legacy
// and XML readers.
#pragma once

#include <cstdint>
#include <string>

namespace hexproof::io {

inline constexpr std::int64_t kVtkVoxel = 11;
inline constexpr std::int64_t kVtkHexahedron = 12;

inline std::string vtk_cell_type_name(std::int64_t type) {
  switch (type) {
    case 0:
      return "empty cell";
    case 1:
      return "vertex";
    case 2:
      return "poly-vertex";
    case 3:
      return "line";
    case 4:
      return "poly-line";
    case 5:
      return "triangle";
    case 6:
      return "triangle strip";
    case 7:
      return "polygon";
    case 8:
      return "pixel";
    case 9:
      return "quad";
    case 10:
      return "tetra";
    case 11:
      return "voxel";
    case 12:
      return "hexahedron";
    case 13:
      return "wedge";
    case 14:
      return "pyramid";
    case 15:
      return "pentagonal prism";
    case 16:
      return "hexagonal prism";
    case 21:
      return "quadratic edge";
    case 22:
      return "quadratic triangle";
    case 23:
      return "quadratic quad";
    case 24:
      return "quadratic tetra";
    case 25:
      return "quadratic hexahedron";
    case 26:
      return "quadratic wedge";
    case 27:
      return "quadratic pyramid";
    case 28:
      return "biquadratic quad";
    case 29:
      return "triquadratic hexahedron";
    case 42:
      return "polyhedron";
    case 72:
      return "Lagrange hexahedron";
    case 79:
      return "Bezier hexahedron";
    default:
      return "unknown cell type";
  }
}

}  // namespace hexproof::io
