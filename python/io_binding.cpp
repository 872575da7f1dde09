// hexproof.read and hexproof.write: the C++ readers and writers (format from the file name).
#include <pybind11/stl.h>

#include <string>

#include "python/bindings.h"
#include "reference/io/mesh_io.h"

namespace hexproof::python {
namespace {

py::dict info_dict(const ReadInfo& info) {
  py::dict d;
  d["format"] = info.format_detail.empty() ? std::string(format_name(info.format)) : info.format_detail;
  d["gzipped"] = info.gzipped;
  d["skipped"] = py::cast(info.skipped);
  return d;
}

// Cell or point data for the .vtu / .vtk writers: integer arrays stay integers (Int64),
// everything else is written as Float64. Arrays are (count,) or (count, components).
void add_field(MeshFields& f, bool cells, const std::string& name, py::handle object) {
  const py::array values = py::array::ensure(object);
  if (!values) throw py::value_error("field '" + name + "' is not an array");
  if (values.ndim() < 1 || values.ndim() > 2) throw py::value_error("field '" + name + "' must be a 1-D or 2-D array");
  const int components = values.ndim() == 2 ? static_cast<int>(values.shape(1)) : 1;
  const char kind = values.dtype().kind();
  if (kind == 'i' || kind == 'u' || kind == 'b') {
    const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(values);
    (cells ? f.cell_ints : f.point_ints).push_back({name, components, {a.data(), a.data() + a.size()}});
  } else if (kind == 'f') {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    (cells ? f.cell_data : f.point_data).push_back({name, components, {a.data(), a.data() + a.size()}});
  } else {
    throw py::value_error("field '" + name + "' must hold numbers");
  }
}

}  // namespace

void bind_io(py::module_& m) {
  m.def(
      "_read",
      [](const std::string& path) {
        ReadResult r;
        {
          py::gil_scoped_release nogil;
          r = read_mesh(path);
        }
        return py::make_tuple(py::cast(std::move(r.mesh)), info_dict(r.info));
      },
      py::arg("path"));
  m.def(
      "_write",
      [](const HexMesh& mesh, const std::string& path, const py::dict& point_data, const py::dict& cell_data) {
        MeshFields f;
        for (auto [k, v] : point_data) add_field(f, false, py::str(k), v);
        for (auto [k, v] : cell_data) add_field(f, true, py::str(k), v);
        py::gil_scoped_release nogil;
        write_mesh(mesh, path, f);
      },
      py::arg("mesh"), py::arg("path"), py::arg("point_data"), py::arg("cell_data"));
}

}  // namespace hexproof::python
