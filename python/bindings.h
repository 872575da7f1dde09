// What the binding files of the `_hexproof` extension share: one registration function per file
// and the checked conversion of Python arguments. See docs/python.md for the Python API.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::python {

namespace py = pybind11;

void bind_exceptions(py::module_& m);
void bind_mesh(py::module_& m);
void bind_io(py::module_& m);
void bind_analysis(py::module_& m);
void bind_generators(py::module_& m);

// Thrown by the bindings when a mesh is not valid: becomes hexproof.InvalidMeshError with the
// names of the failed checks and, when there is one, the report that explains it.
struct InvalidMesh {
  std::string message;
  std::vector<std::string> checks;
  py::object report = py::none();
};

// A HexMesh built from two NumPy arrays, checked: (n, 3) real coordinates, all finite, and
// (m, 8) integer vertex ids in [0, n). Throws py::value_error with hexproof's messages.
HexMesh mesh_from_arrays(const py::array& vertices, const py::array& hexes);

// The names of the failed checks of hexproof::validators::validate on `mesh`, empty when it is valid.
std::vector<std::string> failed_checks(const HexMesh& mesh);

}  // namespace hexproof::python
