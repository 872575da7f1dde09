// hexproof.Mesh: a HexMesh built from NumPy arrays (checked, copied once: a HexMesh owns its
// std::vector storage and cannot view foreign memory), whose `vertices` and `hexes` are
// read-only NumPy views of that storage (no copy on the way out).
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>

#include "python/bindings.h"
#include "reference/io/writer_checks.h"
#include "validators/validate.h"

using namespace hexproof::validators;

namespace hexproof::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

void require_shape(const py::array& a, const char* name, py::ssize_t columns) {
  if (a.ndim() != 2 || a.shape(1) != columns) {
    throw py::value_error(std::string(name) + " must be an (n, " + std::to_string(columns) + ") array, got shape " +
                          shape_text(a));
  }
}

// "hex H references vertex V but the mesh has N": the words of hexproof's writer check.
template <class T>
[[noreturn]] void bad_index(std::size_t i, T v, std::size_t nv) {
  throw py::value_error("hex " + std::to_string(i / 8) + " references vertex " + std::to_string(v) +
                        " but the mesh has " + std::to_string(nv));
}

template <class T>
void copy_ids(const py::array& hexes, std::vector<std::uint32_t>& out, std::size_t nv) {
  const auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(hexes);
  const T* p = a.data();
  const std::size_t n = static_cast<std::size_t>(a.size());
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    bool negative = false;
    if constexpr (std::is_signed_v<T>) negative = p[i] < 0;
    if (negative || static_cast<unsigned long long>(p[i]) >= nv) bad_index(i, p[i], nv);
    out[i] = static_cast<std::uint32_t>(p[i]);
  }
}

std::vector<std::uint32_t> hex_ids(const py::array& hexes, std::size_t nv) {
  require_shape(hexes, "hexes", 8);
  std::vector<std::uint32_t> out;
  const char kind = hexes.dtype().kind();
  const auto size = hexes.dtype().itemsize();
  if (kind == 'i' && size == 4) copy_ids<std::int32_t>(hexes, out, nv);
  else if (kind == 'i') copy_ids<std::int64_t>(hexes, out, nv);  // 8 bytes, or any other signed width
  else if (kind == 'u' && size <= 4) copy_ids<std::uint32_t>(hexes, out, nv);
  else if (kind == 'u') copy_ids<std::uint64_t>(hexes, out, nv);
  else {
    throw py::value_error("hexes must hold integers (vertex ids), got dtype " +
                          py::str(hexes.dtype()).cast<std::string>());
  }
  if (out.size() / 8 > kMaxHexes) throw py::value_error("too many hexes: at most " + std::to_string(kMaxHexes));
  return out;
}

std::vector<double> coordinates(const py::array& vertices) {
  require_shape(vertices, "vertices", 3);
  const char kind = vertices.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::value_error("vertices must hold real numbers, got dtype " +
                          py::str(vertices.dtype()).cast<std::string>());
  }
  if (static_cast<std::size_t>(vertices.shape(0)) > kMaxVertices) {
    throw py::value_error("too many vertices: at most " + std::to_string(kMaxVertices));
  }
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(vertices);
  std::vector<double> out(static_cast<std::size_t>(a.size()));
  if (!out.empty()) std::memcpy(out.data(), a.data(), out.size() * sizeof(double));
  return out;
}

// A read-only NumPy view of `data` (rows x columns) kept alive by `owner`.
template <class T>
py::array view(const std::vector<T>& data, std::size_t columns, py::handle owner) {
  const auto rows = static_cast<py::ssize_t>(data.size() / columns);
  py::array a(py::dtype::of<T>(), {rows, static_cast<py::ssize_t>(columns)}, data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

}  // namespace

HexMesh mesh_from_arrays(const py::array& vertices, const py::array& hexes) {
  HexMesh mesh;
  mesh.coords = coordinates(vertices);
  mesh.hex_vertices = hex_ids(hexes, mesh.vertex_count());
  try {
    io::check_writable(mesh, {});  // non-finite coordinates, in the C++ words
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  return mesh;
}

std::vector<std::string> failed_checks(const HexMesh& mesh) {
  const Topology topo = Topology::build(mesh);
  const ValidationReport report = validate(mesh, topo);
  std::vector<std::string> failed;
  for (const CheckResult& c : report.checks) {
    if (c.failed()) failed.push_back(c.name);
  }
  return failed;
}

void bind_mesh(py::module_& m) {
  py::class_<HexMesh>(m, "Mesh",
                      "A hexahedral mesh: vertices (n, 3) float64 and hexes (m, 8) vertex ids in the "
                      "reference-cell (VTK) order.")
      .def(py::init([](const py::object& vertices, const py::object& hexes) {
             // numpy.asarray here rather than pybind11's caster, so that what NumPy cannot read
             // (ragged lists) raises NumPy's ValueError, not a signature-mismatch TypeError.
             const py::object asarray = py::module_::import("numpy").attr("asarray");
             return mesh_from_arrays(asarray(vertices), asarray(hexes));
           }),
           py::arg("vertices"), py::arg("hexes"),
           "Checks and copies the arrays once (see docs/python.md). Raises ValueError for a wrong shape or "
           "dtype, a vertex id out of range or negative, or a non-finite coordinate.")
      .def_property_readonly(
          "vertices", [](const py::object& self) { return view(self.cast<const HexMesh&>().coords, 3, self); },
          "(n, 3) float64, a read-only view of the mesh's own storage")
      .def_property_readonly(
          "hexes", [](const py::object& self) { return view(self.cast<const HexMesh&>().hex_vertices, 8, self); },
          "(m, 8) uint32, a read-only view of the mesh's own storage")
      .def_property_readonly("vertex_count", &HexMesh::vertex_count)
      .def_property_readonly("hex_count", &HexMesh::hex_count)
      .def_property_readonly(
          "has_feature_tags", [](const HexMesh& h) { return h.feature_tags.has_value(); },
          "Whether the file it was read from carried feature tags (Medit Edges/Ridges/Corners)")
      .def("__eq__", [](const HexMesh& a, const HexMesh& b) { return a == b; })
      .def("__repr__", [](const HexMesh& h) {
        return "<hexproof.Mesh: " + std::to_string(h.vertex_count()) + " vertices, " + std::to_string(h.hex_count()) +
               " hexes>";
      });
}

}  // namespace hexproof::python
